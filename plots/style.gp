# sailcone — the style every plot shares (first written for Fig. 4 of Lawrence & Whorton).
# Embedded into the binary at build time; the plot code appends the data and the plot
# commands. Stable branches black, unstable gray and dashed, as in the paper (readable in
# greyscale); markers in Okabe & Ito's
# colour-blind-safe colours (vermillion, blue, reddish purple).
set encoding utf8
set border 3 lw 1.2
set tics nomirror out scale 0.6
set grid xtics ytics lc rgb '#e6e6e6' lw 1 dt 1
set key outside right top vertical box lw 0.5 spacing 1.15 samplen 2.5 font ',10'
set xzeroaxis lt 1 lc rgb '#c8c8c8' lw 1
set style line 1 lc rgb '#000000' lw 2.4            # stable branch
set style line 2 lc rgb '#9a9a9a' lw 2.4 dt (5,3)    # unstable branch
set style line 3 lc rgb '#000000' pt 7 ps 1.3       # type II.A, stable (filled circle)
set style line 4 lc rgb '#9a9a9a' pt 6 ps 1.6 lw 2  # type II.A, unstable (open circle)
set style line 5 lc rgb '#9a9a9a' pt 4 ps 2.0 lw 2  # type II.B (open square)
set style line 6 lc rgb '#000000' pt 5 ps 2.0 lw 2  # type II.B, stable (filled square)
set style line 7 lc rgb '#D55E00' pt 9 ps 1.2       # birth/death at |cos beta| = 1
set style line 8 lc rgb '#0072B2' pt 13 ps 1.2      # type I stability change
set style line 9 lc rgb '#CC79A7' pt 2 ps 2.0 lw 2.5     # closed form vs numerical disagreement
