set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'
set output 'fig24.png'
set encoding utf8
set key box opaque
set grid
set title 'Final catch-point RMSE (Eq. 4.3) by test set (the paper''s Fig. 24)'
set xlabel 'test throws'
set ylabel 'final-point RMSE (mm, log scale)'
set logscale xy
set xrange [80:1250]
set xtics (100, 200, 500, 1000)
set key outside right top
plot 'fig24.dat' using (strcol(1) eq 'paper' && strcol(2) eq 'bilstm' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#7b2cbf' dt 1 pt 7 title 'bilstm, paper', 'fig24.dat' using (strcol(1) eq 'paper' && strcol(2) eq 'physics' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#2a9d8f' dt 1 pt 7 title 'physics, paper', 'fig24.dat' using (strcol(1) eq 'paper' && strcol(2) eq 'parabola' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#e76f51' dt 1 pt 7 title 'parabola, paper', 'fig24.dat' using (strcol(1) eq 'paper' && strcol(2) eq 'knn' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#264653' dt 1 pt 7 title 'knn, paper', 'fig24.dat' using (strcol(1) eq 'paper' && strcol(2) eq 'mean' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#8d99ae' dt 1 pt 7 title 'mean, paper', 'fig24.dat' using (strcol(1) eq 'paper' && strcol(2) eq 'ekf' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#f4a261' dt 1 pt 7 title 'ekf, paper', 'fig24.dat' using (strcol(1) eq 'realistic' && strcol(2) eq 'bilstm' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#7b2cbf' dt 2 pt 6 title 'bilstm, realistic', 'fig24.dat' using (strcol(1) eq 'realistic' && strcol(2) eq 'physics' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#2a9d8f' dt 2 pt 6 title 'physics, realistic', 'fig24.dat' using (strcol(1) eq 'realistic' && strcol(2) eq 'parabola' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#e76f51' dt 2 pt 6 title 'parabola, realistic', 'fig24.dat' using (strcol(1) eq 'realistic' && strcol(2) eq 'knn' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#264653' dt 2 pt 6 title 'knn, realistic', 'fig24.dat' using (strcol(1) eq 'realistic' && strcol(2) eq 'mean' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#8d99ae' dt 2 pt 6 title 'mean, realistic', 'fig24.dat' using (strcol(1) eq 'realistic' && strcol(2) eq 'ekf' ? $3 : NaN):4 with linespoints lw 2 lc rgb '#f4a261' dt 2 pt 6 title 'ekf, realistic'
