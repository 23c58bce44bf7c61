set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'
set output 'decision_frames.png'
set encoding utf8
set key box opaque
set grid
set title 'Final-point RMSE by the frames observed before deciding (realistic regime)'
set xlabel 'frames observed'
set ylabel 'final-point RMSE (mm, log scale)'
set logscale y
set xrange [3.5:12.5]
set xtics 2
set datafile separator ','
plot 'decision_frames.csv' using (strcol(1) eq 'realistic' ? $2 : NaN):3 with linespoints lw 2 pt 7 lc rgb '#2a9d8f' title 'physics (drag)', '' using (strcol(1) eq 'realistic' ? $2 : NaN):4 with linespoints lw 2 pt 7 lc rgb '#f4a261' title 'ekf (drag + lift)', '' using (strcol(1) eq 'realistic' ? $2 : NaN):5 with linespoints lw 2 dt 2 pt 6 lc rgb '#f4a261' title 'ekf, predicted by its covariance'
