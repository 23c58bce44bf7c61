set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'
set output 'error-per-frame.png'
set encoding utf8
set key box opaque
set grid
set title 'Reconstruction error per frame, image pipeline, 50 throws'
set xlabel 'frame (60 fps; 1 = launch)'
set ylabel 'mean error (mm, log scale)'
set logscale y
set xrange [0.5:17.5]
set xtics 1
set key outside right top
set datafile missing 'NaN'
plot 'error-per-frame.dat' using 1:2 with linespoints lw 2 title 'C1 + C3', 'error-per-frame.dat' using 1:3 with linespoints lw 2 title 'C1 + C4', 'error-per-frame.dat' using 1:4 with linespoints lw 2 title 'C2 + C3', 'error-per-frame.dat' using 1:5 with linespoints lw 2 title 'C1 + C2 + C3', 'error-per-frame.dat' using 1:6 with linespoints lw 2 title 'C1 + C2 + C4', 'error-per-frame.dat' using 1:7 with linespoints lw 2 title 'C1 + C3 + C4', 'error-per-frame.dat' using 1:8 with linespoints lw 2 title 'C2 + C3 + C4', 'error-per-frame.dat' using 1:9 with linespoints lw 2 title 'C1 + C2 + C3 + C4'
