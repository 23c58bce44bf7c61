set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'
set output 'front.png'
set encoding utf8
set key box opaque
set grid
set xlabel 'network price (EUR, list prices of 2026-12)'
set ylabel 'worst lane: error per frame (mm)'
set logscale y
set title 'three lanes of the plant cell: networks visited and the front'
plot 'front-visited.dat' using 1:2 with points pt 7 ps 0.4 lc rgb '#bbbbbb' title 'visited', 'front-front.dat' using 1:2 with steps lw 2 lc rgb '#1f77b4' title 'front (analytic)', 'front-placed.dat' using 1:2 with points pt 5 ps 1.2 lc rgb '#1f77b4' title 'placed', 'front-placed.dat' using 1:3 with points pt 9 ps 1.4 lc rgb '#d62728' title 'measured (image pipeline, worst lane)', 1.0 with lines dt 2 lc rgb '#444444' title 'target'
