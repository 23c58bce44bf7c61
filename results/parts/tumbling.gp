set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'
set output 'tumbling.png'
set encoding utf8
set key box opaque
set grid
set xlabel 'y (m, along the throw)'
set ylabel 'x (m)'
set zlabel 'z (m)'
set view 65, 20
set xyplane 0
set title 'Throw 0 of each part, every frame at 60 fps'
splot 'cylinder-axis.dat' using 2:1:3:5:4:6 with vectors nohead lw 3 title 'cylinder (its axis)', 'box-axis.dat' using 2:1:3:5:4:6 with vectors nohead lw 3 title 'box (its long edge)', 'bracket-axis.dat' using 2:1:3:5:4:6 with vectors nohead lw 3 title 'bracket (its axis of least inertia)'
