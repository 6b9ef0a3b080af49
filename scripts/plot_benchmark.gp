# Chart of benchmark_policies.sh's results: the mean episode duration per policy with its 95 % CI (left) and the
# distribution of the durations per policy as box plots (right: median, quartiles, 1.5 IQR whiskers, outliers).
# Usage: gnuplot -e "csv='benchmark.csv'; png='benchmark.png'; server='minisim'; files='a.episodes b.episodes';
#                    names='hold hand'; cycle_s=0.1" scripts/plot_benchmark.gp
set datafile separator ","
set terminal pngcairo size 1200,500 noenhanced
set output png
set multiplot layout 1,2 title sprintf("Keepaway 3v2 keeper policies on %s", server)
set title "mean episode duration, 95% CI"
set ylabel "episode duration (s)"
set style data histogram
set style histogram errorbars gap 2 lw 1.5
set style fill solid 0.7 border -1
set boxwidth 0.8
set yrange [0:*]
set grid ytics
unset key
plot csv using 3:5:xtic(1) skip 1 title "mean" lc rgb "#3b75af"
set datafile separator "\t"
set title "distribution of the episode durations"
set style data boxplot
set style boxplot outliers pointtype 7
set boxwidth 0.5
set xtics ()
do for [i=1:words(names)] { set xtics add (word(names, i) i) }
set xrange [0.4:words(names) + 0.6]
plot for [i=1:words(files)] word(files, i) using (i):($4 * cycle_s) lc rgb "#3b75af" ps 0.3
unset multiplot
