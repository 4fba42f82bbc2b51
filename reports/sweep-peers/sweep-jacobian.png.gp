# Draws sweep-jacobian.png from sweep-plot.dat; run `gnuplot sweep-jacobian.png.gp` in this directory.
set terminal pngcairo size 1280,1700 font 'DejaVu Sans,10' linewidth 1.2
set output 'sweep-jacobian.png'
set datafile missing 'nan'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'distance to the lock approached, 1 - |sin {/Symbol q}|  (lock to the right)'
set ylabel 'relative error of J, worst output block  (0 drawn at 10^{-18})'
set grid xtics ytics mxtics mytics lc rgb '#dddddd'
set key outside below center horizontal maxcols 4 font ',9'
set xrange [0.3:3.33333e-34]
set yrange [1e-18:*]
set logscale x2
set x2range [0.3:3.33333e-34]
set x2label 'cos {/Symbol q}  (c'' for the output)'
set xtics nomirror
set x2tics font ',8' ('10^{-1}' 0.00501256, '10^{-2}' 5.00013e-05, '10^{-3}' 5e-07, '10^{-4}' 5e-09, '10^{-5}' 5e-11, '10^{-6}' 5e-13, '10^{-7}' 5e-15, '10^{-8}' 5e-17, '10^{-9}' 5e-19, '10^{-10}' 5e-21, '10^{-11}' 5e-23, '10^{-12}' 5e-25, '10^{-13}' 5e-27, '10^{-14}' 5e-29, '10^{-15}' 5e-31, '10^{-16}' 5e-33)
set multiplot layout 3,2 title 'Jacobian error vs distance to gimbal lock (worst over directions and poles; non-finite results not drawn)' font ',13'
set title 'output\_lock: 8 directions'
plot 'sweep-plot.dat' index 0 using 2:3 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 2 using 2:3 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian (110 non-finite)', \
     'sweep-plot.dat' index 3 using 2:3 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 4 using 2:3 with linespoints lw 5.2 pt 12 ps 0.6 lc rgb '#66a61e' dt 1 title 'ceres\_rotation', \
     'sweep-plot.dat' index 0 using 6:9 with lines dt 2 lw 1.5 lc rgb '#444444' title '{/Symbol k} u (first direction)'
set title 'pitch\_family: 6 directions'
plot 'sweep-plot.dat' index 17 using 2:3 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 19 using 2:3 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian (14 non-finite)', \
     'sweep-plot.dat' index 20 using 2:3 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 21 using 2:3 with linespoints lw 5.2 pt 12 ps 0.6 lc rgb '#66a61e' dt 1 title 'ceres\_rotation', \
     'sweep-plot.dat' index 17 using 6:9 with lines dt 2 lw 1.5 lc rgb '#444444' title '{/Symbol k} u (first direction)'
set title 'roll\_yaw\_family: 6 directions'
plot 'sweep-plot.dat' index 34 using 2:3 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 36 using 2:3 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian (10 non-finite)', \
     'sweep-plot.dat' index 37 using 2:3 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 38 using 2:3 with linespoints lw 5.2 pt 12 ps 0.6 lc rgb '#66a61e' dt 1 title 'ceres\_rotation (1 non-finite)', \
     'sweep-plot.dat' index 34 using 6:9 with lines dt 2 lw 1.5 lc rgb '#444444' title '{/Symbol k} u (first direction)'
set title 'input\_lock: 6 directions ({/Symbol q} = input pitch)'
plot 'sweep-plot.dat' index 51 using 2:3 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 53 using 2:3 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian (6 non-finite)', \
     'sweep-plot.dat' index 54 using 2:3 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 55 using 2:3 with linespoints lw 5.2 pt 12 ps 0.6 lc rgb '#66a61e' dt 1 title 'ceres\_rotation', \
     'sweep-plot.dat' index 51 using 6:9 with lines dt 2 lw 1.5 lc rgb '#444444' title '{/Symbol k} u (first direction)'
set title 'compose\_output\_lock: 8 directions'
plot 'sweep-plot.dat' index 68 using 2:3 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 70 using 2:3 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian', \
     'sweep-plot.dat' index 71 using 2:3 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value'
set title 'compose\_pitch\_sum: 6 directions'
plot 'sweep-plot.dat' index 85 using 2:3 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 87 using 2:3 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian', \
     'sweep-plot.dat' index 88 using 2:3 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value'
unset multiplot
