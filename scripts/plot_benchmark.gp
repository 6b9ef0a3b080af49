# Bar chart of benchmark_policies.sh's CSV: mean episode duration per policy with 95 % confidence intervals.
# Usage: gnuplot -e "csv='benchmark.csv'; png='benchmark.png'; server='minisim'" scripts/plot_benchmark.gp
set datafile separator ","
set terminal pngcairo size 800,500 noenhanced
set output png
set title sprintf("Keepaway 3v2 keeper policies on %s (mean episode duration, 95%% CI)", server)
set ylabel "episode duration (s)"
set style data histogram
set style histogram errorbars gap 2 lw 1.5
set style fill solid 0.7 border -1
set boxwidth 0.8
set yrange [0:*]
set grid ytics
unset key
plot csv using 3:5:xtic(1) skip 1 title "mean" lc rgb "#3b75af"
