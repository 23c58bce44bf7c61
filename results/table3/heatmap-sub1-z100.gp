set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'
set output 'heatmap-sub1-z100.png'
set encoding utf8
set key box opaque
set grid
set title 'One camera at z = 100 mm aimed at the launch point: error of sub-trajectory 1 (frames 1-5)'
set xlabel 'camera x (mm)'
set ylabel 'camera y (mm)'
set cblabel 'sum of the frames'' errors (mm, log scale; 1000 per lost frame)'
set logscale cb
set cbrange [0.1:10000]
set size ratio -1
set palette defined (0 '#0b3d91', 1 '#2a9d8f', 2 '#e9c46a', 3 '#e76f51', 4 '#9b2226')
set xrange [-1600:1600]
set yrange [-600:3600]
set key off
set label 1 'launch' at 0,0 point pt 7 ps 1.5 lc rgb 'black' offset 1,0.5 front
set label 2 'catch plane' at 600,2900 offset 0,0.8 front
set arrow 1 from -1500,2900 to 1500,2900 nohead dt 2 lw 2 lc rgb 'black' front
plot 'heatmap-z100.dat' using 1:2:3 with points pt 5 ps 1.3 lc palette
