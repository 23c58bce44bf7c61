set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'
set output 'horizon.png'
set encoding utf8
set key box opaque
set grid
set datafile separator ','
set xlabel 'observed (s)'
set ylabel 'error at the plane (mm)'
set logscale y
set yrange [1:200]
set key outside right top
plot 'cross_validation.csv' using 2:(strcol(1) eq 'physics' ? $5 : 1/0) with linespoints lw 2 pt 7 lc rgb '#2a9d8f' title 'physics median', 'cross_validation.csv' using 2:(strcol(1) eq 'physics' ? $6 : 1/0) with linespoints lw 1 dt 2 pt 6 lc rgb '#2a9d8f' title 'physics 90th', 'cross_validation.csv' using 2:(strcol(1) eq 'ekf' ? $5 : 1/0) with linespoints lw 2 pt 7 lc rgb '#f4a261' title 'ekf median', 'cross_validation.csv' using 2:(strcol(1) eq 'ekf' ? $6 : 1/0) with linespoints lw 1 dt 2 pt 6 lc rgb '#f4a261' title 'ekf 90th', 'cross_validation.csv' using 2:(strcol(1) eq 'quadratic' ? $5 : 1/0) with linespoints lw 2 pt 7 lc rgb '#8d99ae' title 'quadratic median', 'cross_validation.csv' using 2:(strcol(1) eq 'quadratic' ? $6 : 1/0) with linespoints lw 1 dt 2 pt 6 lc rgb '#8d99ae' title 'quadratic 90th', 'cross_validation.csv' using 2:(strcol(1) eq 'ballistic' ? $5 : 1/0) with linespoints lw 2 pt 7 lc rgb '#264653' title 'ballistic median', 'cross_validation.csv' using 2:(strcol(1) eq 'ballistic' ? $6 : 1/0) with linespoints lw 1 dt 2 pt 6 lc rgb '#264653' title 'ballistic 90th', 'cross_validation.csv' using 2:(strcol(1) eq 'drag-spin-ls' ? $5 : 1/0) with linespoints lw 2 pt 7 lc rgb '#e76f51' title 'drag-spin-ls median', 'cross_validation.csv' using 2:(strcol(1) eq 'drag-spin-ls' ? $6 : 1/0) with linespoints lw 1 dt 2 pt 6 lc rgb '#e76f51' title 'drag-spin-ls 90th', 'cross_validation.csv' using 2:(strcol(1) eq 'drag-spin-map' ? $5 : 1/0) with linespoints lw 2 pt 7 lc rgb '#6a4c93' title 'drag-spin-map median', 'cross_validation.csv' using 2:(strcol(1) eq 'drag-spin-map' ? $6 : 1/0) with linespoints lw 1 dt 2 pt 6 lc rgb '#6a4c93' title 'drag-spin-map 90th', 'cross_validation.csv' using 2:(strcol(1) eq 'physics-uncorrected' ? $5 : 1/0) with linespoints lw 2 pt 7 lc rgb '#b5838d' title 'physics-uncorrected median', 'cross_validation.csv' using 2:(strcol(1) eq 'physics-uncorrected' ? $6 : 1/0) with linespoints lw 1 dt 2 pt 6 lc rgb '#b5838d' title 'physics-uncorrected 90th'
