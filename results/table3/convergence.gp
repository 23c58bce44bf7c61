set terminal pngcairo size 960,600 enhanced font 'DejaVu Sans,12'
set output 'convergence.png'
set encoding utf8
set key box opaque
set grid
set title 'Searching one camera position: best total error against evaluations'
set xlabel 'objective evaluations'
set ylabel 'best total error so far (mm)'
set logscale xy
set key top right
plot 'convergence-grid-100mm.dat' using 1:2 with steps lw 2 title 'dense 100 mm grid', 'convergence-grid-paper.dat' using 1:2 with steps lw 2 title "paper's grid (500, 250, 100 mm)", 'convergence-nlopt.dat' using 1:2 with steps lw 2 title 'NLopt ISRES + SBPLX (throwcam plan)'
