set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'
set output 'scene-top.png'
set encoding utf8
set key box opaque
set grid
set title 'The paper''s scene from above'
set xlabel 'x (m)'
set ylabel 'y (m, throw direction)'
set size ratio -1
set xrange [-1.6:1.6]
set yrange [-0.8:3.6]
set key outside right top
set arrow 1 from -1.5,2.90 to 1.5,2.90 nohead dt 3 lc rgb 'black'
set label 1 'catch plane' at 0.5,2.90 offset 0,0.7
plot 'scene-paper-frusta.dat' using 1:2 with lines lc rgb '#7f7f7f' dt 2 title "paper's cameras' view (1 m)", 'scene-planned-frusta.dat' using 1:2 with lines lc rgb '#e76f51' title 'planned cameras'' view (1 m)', 'scene-flight.dat' using 1:2 with lines lw 3 lc rgb '#2a9d8f' title 'nominal flight', 'scene-paper-cameras.dat' using 1:2 with points pt 7 ps 1.6 lc rgb '#264653' title "paper's cameras (Table 3)", 'scene-paper-cameras.dat' using 1:2:4 with labels offset 1.2,0.8 notitle, 'scene-planned-cameras.dat' using 1:2 with points pt 9 ps 1.8 lc rgb '#e76f51' title 'throwcam plan (3 free-aim cameras)', 'scene-planned-cameras.dat' using 1:2:4 with labels offset 1.2,-0.8 notitle
