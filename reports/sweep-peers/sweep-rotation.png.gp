# Draws sweep-rotation.png from sweep-plot.dat; run `gnuplot sweep-rotation.png.gp` in this directory.
set terminal pngcairo size 1280,1700 font 'DejaVu Sans,10' linewidth 1.2
set output 'sweep-rotation.png'
set datafile missing 'nan'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'distance to the lock approached, 1 - |sin {/Symbol q}|  (lock to the right)'
set ylabel 'geodesic angle to the exact rotation, units of u = 2^{-53}  (0 drawn at 0.1)'
set grid xtics ytics mxtics mytics lc rgb '#dddddd'
set key outside below center horizontal maxcols 4 font ',9'
set xrange [0.3:3.33333e-34]
set yrange [0.1:*]
set logscale x2
set x2range [0.3:3.33333e-34]
set x2label 'cos {/Symbol q}  (c'' for the output)'
set xtics nomirror
set x2tics font ',8' ('10^{-1}' 0.00501256, '10^{-2}' 5.00013e-05, '10^{-3}' 5e-07, '10^{-4}' 5e-09, '10^{-5}' 5e-11, '10^{-6}' 5e-13, '10^{-7}' 5e-15, '10^{-8}' 5e-17, '10^{-9}' 5e-19, '10^{-10}' 5e-21, '10^{-11}' 5e-23, '10^{-12}' 5e-25, '10^{-13}' 5e-27, '10^{-14}' 5e-29, '10^{-15}' 5e-31, '10^{-16}' 5e-33)
set multiplot layout 3,2 title 'Rotation error of the returned pose vs distance to gimbal lock (worst over directions and poles; non-finite poses not drawn)' font ',13'
set title 'output\_lock: 8 directions'
plot 'sweep-plot.dat' index 0 using 4:5 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 1 using 4:5 with linespoints lw 6.25 pt 6 ps 0.6 lc rgb '#d95f02' dt 1 title 'mrpt\_cpose3d', \
     'sweep-plot.dat' index 2 using 4:5 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian', \
     'sweep-plot.dat' index 3 using 4:5 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 4 using 4:5 with linespoints lw 5.2 pt 12 ps 0.6 lc rgb '#66a61e' dt 1 title 'ceres\_rotation', \
     'sweep-plot.dat' index 5 using 4:5 with linespoints lw 4.85 pt 14 ps 0.6 lc rgb '#e6ab02' dt 1 title 'kdl\_frame', \
     'sweep-plot.dat' index 6 using 4:5 with linespoints lw 4.5 pt 4 ps 0.6 lc rgb '#a6761d' dt 1 title 'tf2\_transform', \
     'sweep-plot.dat' index 7 using 4:5 with linespoints lw 4.15 pt 6 ps 0.6 lc rgb '#1b9e77' dt 1 title 'bullet\_euler\_zyx', \
     'sweep-plot.dat' index 8 using 4:5 with linespoints lw 3.8 pt 8 ps 0.6 lc rgb '#d95f02' dt 1 title 'bullet\_euler\_ypr', \
     'sweep-plot.dat' index 9 using 4:5 with linespoints lw 3.45 pt 10 ps 0.6 lc rgb '#7570b3' dt 1 title 'urdf\_rotation', \
     'sweep-plot.dat' index 10 using 4:5 with linespoints lw 3.1 pt 12 ps 0.6 lc rgb '#e7298a' dt 1 title 'eigen\_euler\_angles', \
     'sweep-plot.dat' index 11 using 4:5 with linespoints lw 2.75 pt 14 ps 0.6 lc rgb '#66a61e' dt 1 title 'eigen\_euler\_system', \
     'sweep-plot.dat' index 12 using 4:5 with linespoints lw 2.4 pt 4 ps 0.6 lc rgb '#e6ab02' dt 1 title 'scipy\_from\_matrix\_xyz', \
     'sweep-plot.dat' index 13 using 4:5 with linespoints lw 2.05 pt 6 ps 0.6 lc rgb '#a6761d' dt 1 title 'scipy\_inv\_xyz', \
     'sweep-plot.dat' index 14 using 4:5 with linespoints lw 1.7 pt 8 ps 0.6 lc rgb '#1b9e77' dt 1 title 'transforms3d\_mat2euler\_sxyz', \
     'sweep-plot.dat' index 15 using 4:5 with linespoints lw 1.35 pt 10 ps 0.6 lc rgb '#d95f02' dt 1 title 'transforms3d\_quat2euler\_sxyz', \
     'sweep-plot.dat' index 16 using 4:5 with linespoints lw 1 pt 12 ps 0.6 lc rgb '#7570b3' dt 1 title 'pykdl\_get\_rpy'
set title 'pitch\_family: 6 directions'
plot 'sweep-plot.dat' index 17 using 4:5 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 18 using 4:5 with linespoints lw 6.25 pt 6 ps 0.6 lc rgb '#d95f02' dt 1 title 'mrpt\_cpose3d', \
     'sweep-plot.dat' index 19 using 4:5 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian', \
     'sweep-plot.dat' index 20 using 4:5 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 21 using 4:5 with linespoints lw 5.2 pt 12 ps 0.6 lc rgb '#66a61e' dt 1 title 'ceres\_rotation', \
     'sweep-plot.dat' index 22 using 4:5 with linespoints lw 4.85 pt 14 ps 0.6 lc rgb '#e6ab02' dt 1 title 'kdl\_frame', \
     'sweep-plot.dat' index 23 using 4:5 with linespoints lw 4.5 pt 4 ps 0.6 lc rgb '#a6761d' dt 1 title 'tf2\_transform', \
     'sweep-plot.dat' index 24 using 4:5 with linespoints lw 4.15 pt 6 ps 0.6 lc rgb '#1b9e77' dt 1 title 'bullet\_euler\_zyx', \
     'sweep-plot.dat' index 25 using 4:5 with linespoints lw 3.8 pt 8 ps 0.6 lc rgb '#d95f02' dt 1 title 'bullet\_euler\_ypr', \
     'sweep-plot.dat' index 26 using 4:5 with linespoints lw 3.45 pt 10 ps 0.6 lc rgb '#7570b3' dt 1 title 'urdf\_rotation', \
     'sweep-plot.dat' index 27 using 4:5 with linespoints lw 3.1 pt 12 ps 0.6 lc rgb '#e7298a' dt 1 title 'eigen\_euler\_angles', \
     'sweep-plot.dat' index 28 using 4:5 with linespoints lw 2.75 pt 14 ps 0.6 lc rgb '#66a61e' dt 1 title 'eigen\_euler\_system', \
     'sweep-plot.dat' index 29 using 4:5 with linespoints lw 2.4 pt 4 ps 0.6 lc rgb '#e6ab02' dt 1 title 'scipy\_from\_matrix\_xyz', \
     'sweep-plot.dat' index 30 using 4:5 with linespoints lw 2.05 pt 6 ps 0.6 lc rgb '#a6761d' dt 1 title 'scipy\_inv\_xyz', \
     'sweep-plot.dat' index 31 using 4:5 with linespoints lw 1.7 pt 8 ps 0.6 lc rgb '#1b9e77' dt 1 title 'transforms3d\_mat2euler\_sxyz', \
     'sweep-plot.dat' index 32 using 4:5 with linespoints lw 1.35 pt 10 ps 0.6 lc rgb '#d95f02' dt 1 title 'transforms3d\_quat2euler\_sxyz', \
     'sweep-plot.dat' index 33 using 4:5 with linespoints lw 1 pt 12 ps 0.6 lc rgb '#7570b3' dt 1 title 'pykdl\_get\_rpy'
set title 'roll\_yaw\_family: 6 directions'
plot 'sweep-plot.dat' index 34 using 4:5 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 35 using 4:5 with linespoints lw 6.25 pt 6 ps 0.6 lc rgb '#d95f02' dt 1 title 'mrpt\_cpose3d', \
     'sweep-plot.dat' index 36 using 4:5 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian', \
     'sweep-plot.dat' index 37 using 4:5 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 38 using 4:5 with linespoints lw 5.2 pt 12 ps 0.6 lc rgb '#66a61e' dt 1 title 'ceres\_rotation', \
     'sweep-plot.dat' index 39 using 4:5 with linespoints lw 4.85 pt 14 ps 0.6 lc rgb '#e6ab02' dt 1 title 'kdl\_frame', \
     'sweep-plot.dat' index 40 using 4:5 with linespoints lw 4.5 pt 4 ps 0.6 lc rgb '#a6761d' dt 1 title 'tf2\_transform', \
     'sweep-plot.dat' index 41 using 4:5 with linespoints lw 4.15 pt 6 ps 0.6 lc rgb '#1b9e77' dt 1 title 'bullet\_euler\_zyx', \
     'sweep-plot.dat' index 42 using 4:5 with linespoints lw 3.8 pt 8 ps 0.6 lc rgb '#d95f02' dt 1 title 'bullet\_euler\_ypr', \
     'sweep-plot.dat' index 43 using 4:5 with linespoints lw 3.45 pt 10 ps 0.6 lc rgb '#7570b3' dt 1 title 'urdf\_rotation', \
     'sweep-plot.dat' index 44 using 4:5 with linespoints lw 3.1 pt 12 ps 0.6 lc rgb '#e7298a' dt 1 title 'eigen\_euler\_angles', \
     'sweep-plot.dat' index 45 using 4:5 with linespoints lw 2.75 pt 14 ps 0.6 lc rgb '#66a61e' dt 1 title 'eigen\_euler\_system', \
     'sweep-plot.dat' index 46 using 4:5 with linespoints lw 2.4 pt 4 ps 0.6 lc rgb '#e6ab02' dt 1 title 'scipy\_from\_matrix\_xyz', \
     'sweep-plot.dat' index 47 using 4:5 with linespoints lw 2.05 pt 6 ps 0.6 lc rgb '#a6761d' dt 1 title 'scipy\_inv\_xyz', \
     'sweep-plot.dat' index 48 using 4:5 with linespoints lw 1.7 pt 8 ps 0.6 lc rgb '#1b9e77' dt 1 title 'transforms3d\_mat2euler\_sxyz', \
     'sweep-plot.dat' index 49 using 4:5 with linespoints lw 1.35 pt 10 ps 0.6 lc rgb '#d95f02' dt 1 title 'transforms3d\_quat2euler\_sxyz', \
     'sweep-plot.dat' index 50 using 4:5 with linespoints lw 1 pt 12 ps 0.6 lc rgb '#7570b3' dt 1 title 'pykdl\_get\_rpy'
set title 'input\_lock: 6 directions ({/Symbol q} = input pitch)'
plot 'sweep-plot.dat' index 51 using 4:5 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 52 using 4:5 with linespoints lw 6.25 pt 6 ps 0.6 lc rgb '#d95f02' dt 1 title 'mrpt\_cpose3d', \
     'sweep-plot.dat' index 53 using 4:5 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian', \
     'sweep-plot.dat' index 54 using 4:5 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 55 using 4:5 with linespoints lw 5.2 pt 12 ps 0.6 lc rgb '#66a61e' dt 1 title 'ceres\_rotation', \
     'sweep-plot.dat' index 56 using 4:5 with linespoints lw 4.85 pt 14 ps 0.6 lc rgb '#e6ab02' dt 1 title 'kdl\_frame', \
     'sweep-plot.dat' index 57 using 4:5 with linespoints lw 4.5 pt 4 ps 0.6 lc rgb '#a6761d' dt 1 title 'tf2\_transform', \
     'sweep-plot.dat' index 58 using 4:5 with linespoints lw 4.15 pt 6 ps 0.6 lc rgb '#1b9e77' dt 1 title 'bullet\_euler\_zyx', \
     'sweep-plot.dat' index 59 using 4:5 with linespoints lw 3.8 pt 8 ps 0.6 lc rgb '#d95f02' dt 1 title 'bullet\_euler\_ypr', \
     'sweep-plot.dat' index 60 using 4:5 with linespoints lw 3.45 pt 10 ps 0.6 lc rgb '#7570b3' dt 1 title 'urdf\_rotation', \
     'sweep-plot.dat' index 61 using 4:5 with linespoints lw 3.1 pt 12 ps 0.6 lc rgb '#e7298a' dt 1 title 'eigen\_euler\_angles', \
     'sweep-plot.dat' index 62 using 4:5 with linespoints lw 2.75 pt 14 ps 0.6 lc rgb '#66a61e' dt 1 title 'eigen\_euler\_system', \
     'sweep-plot.dat' index 63 using 4:5 with linespoints lw 2.4 pt 4 ps 0.6 lc rgb '#e6ab02' dt 1 title 'scipy\_from\_matrix\_xyz', \
     'sweep-plot.dat' index 64 using 4:5 with linespoints lw 2.05 pt 6 ps 0.6 lc rgb '#a6761d' dt 1 title 'scipy\_inv\_xyz', \
     'sweep-plot.dat' index 65 using 4:5 with linespoints lw 1.7 pt 8 ps 0.6 lc rgb '#1b9e77' dt 1 title 'transforms3d\_mat2euler\_sxyz', \
     'sweep-plot.dat' index 66 using 4:5 with linespoints lw 1.35 pt 10 ps 0.6 lc rgb '#d95f02' dt 1 title 'transforms3d\_quat2euler\_sxyz', \
     'sweep-plot.dat' index 67 using 4:5 with linespoints lw 1 pt 12 ps 0.6 lc rgb '#7570b3' dt 1 title 'pykdl\_get\_rpy'
set title 'compose\_output\_lock: 8 directions'
plot 'sweep-plot.dat' index 68 using 4:5 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 70 using 4:5 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian', \
     'sweep-plot.dat' index 71 using 4:5 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 73 using 4:5 with linespoints lw 4.85 pt 14 ps 0.6 lc rgb '#e6ab02' dt 1 title 'kdl\_frame'
set title 'compose\_pitch\_sum: 6 directions'
plot 'sweep-plot.dat' index 85 using 4:5 with linespoints lw 6.6 pt 4 ps 0.6 lc rgb '#1b9e77' dt 1 title 'analytic', \
     'sweep-plot.dat' index 87 using 4:5 with linespoints lw 5.9 pt 8 ps 0.6 lc rgb '#7570b3' dt 1 title 'mrpt\_pdf\_gaussian', \
     'sweep-plot.dat' index 88 using 4:5 with linespoints lw 5.55 pt 10 ps 0.6 lc rgb '#e7298a' dt 1 title 'ceres\_jet\_value', \
     'sweep-plot.dat' index 90 using 4:5 with linespoints lw 4.85 pt 14 ps 0.6 lc rgb '#e6ab02' dt 1 title 'kdl\_frame'
unset multiplot
