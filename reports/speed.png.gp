set terminal pngcairo size 1100,520 font 'Sans,10'
set output 'speed.png'
set title 'Time per pose with J, batches of 4096 generic poses (median of the repetitions)'
set ylabel 'ns per pose (log scale)'
set logscale y
set grid ytics
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set xtics rotate by -30 nomirror noenhanced
set key top left
plot 'speed.dat' using 2:xtic(1) title '1 thread' lc rgb '#1b9e77', '' using 3 title '2 threads (wall time per pose)' lc rgb '#7570b3'
