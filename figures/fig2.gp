# Figure 2 of Bizon et al. (1998): the dimensionless wavelength lambda* = lambda/H
# against f* at Gamma = 3, for N = 2.71 and N = 5.42, with error bars, and the
# Figure 1 panels (a) and (b) (Gamma = 3, N = 5.42) marked.
#
#   gnuplot -e "data='data/fig2'; out='figures/fig2'" figures/fig2.gp
#
# Reads data/curve.csv (written by `fig2 verdict`: depth, f_star, lambda_star,
# sigma, seeds, box_bound, box; the recorded patterned points with lambda <= L/2,
# drawn open where the box holds fewer than three wavelengths, as diamonds where
# the box is wider than the paper's 100 D) and
# fig1/summary.csv (panels a and b: columns panel, f_star, lambda_star, settled),
# where fig1 is the Figure 1 folder beside data unless named.
# Log-log axes, as the paper's. Writes out.png and out.pdf.

if (!exists("data")) data = 'data/fig2'
if (!exists("fig1")) fig1 = system("dirname '".data."'").'/fig1'
if (!exists("out")) out = 'figures/fig2'
set encoding utf8

readable(f) = int(system(sprintf("[ -r '%s' ] && echo 1 || echo 0", f)))
curve = data.'/curve.csv'
panels = fig1.'/summary.csv'
rows(f, depth) = int(system(sprintf("awk -F, -v d=%s '!/^#/ && NR > 1 && $1 + 0 == d' '%s' 2>/dev/null | wc -l", depth, f)))
widest(f) = real(system(sprintf("awk -F, 'BEGIN { w = 0 } !/^#/ && NR > 1 && $7 + 0 > w { w = $7 + 0 } END { print w }' '%s' 2>/dev/null || echo 0", f)))

outdir = system(sprintf("dirname '%s'", out))
system(sprintf("mkdir -p '%s'", outdir))
has_cairo_png = strstrt(GPVAL_TERMINALS, " pngcairo ") > 0
has_cairo_pdf = strstrt(GPVAL_TERMINALS, " pdfcairo ") > 0

set datafile separator ','
set logscale xy
set xrange [0.12:1.2]
set xtics ("0.15" 0.15, "0.2" 0.2, "0.3" 0.3, "0.5" 0.5, "0.7" 0.7, "1" 1.0)
set ytics ("1" 1, "2" 2, "3" 3, "5" 5, "7" 7, "10" 10, "20" 20)
set yrange [1:20]
set xlabel "f* = f (H/g)^{1/2}"
set ylabel "λ* = λ / H"
set key top right box opaque
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set title "Wavelength against frequency at Γ = 3 (Bizon et al. 1998, Fig. 2; ".data.")"

n271 = readable(curve) ? rows(curve, "2.71") : 0
n542 = readable(curve) ? rows(curve, "5.42") : 0
wide = readable(curve) ? widest(curve) : 0
src = readable(curve) ? curve : '/dev/null'
marks = readable(panels) ? panels : '/dev/null'

do for [kind in "png pdf"] {
  if (kind eq "png") {
    if (has_cairo_png) { set terminal pngcairo size 1000,750 font "Sans,12" } \
    else { set terminal png size 1000,750 }
  } else {
    if (!has_cairo_pdf) { print "fig2.gp: no pdfcairo terminal; ".out.".pdf not written"; continue }
    set terminal pdfcairo size 7in,5.25in font "Sans,11"
  }
  set output out.'.'.kind
  plot src every ::1 using ($1 == 2.71 && $6 == 0 && $7 <= 100 ? $2 : NaN):3:4 with yerrorbars pt 7 ps 1.2 \
         lc rgb "#1f77b4" title sprintf("N = 2.71 (%d points)", n271), \
       src every ::1 using ($1 == 2.71 && $6 == 1 ? $2 : NaN):3:4 with yerrorbars pt 6 ps 1.2 lc rgb "#1f77b4" \
         notitle, \
       src every ::1 using ($1 == 2.71 && $6 == 0 && $7 > 100 ? $2 : NaN):3:4 with yerrorbars pt 13 ps 1.5 \
         lc rgb "#1f77b4" notitle, \
       src every ::1 using ($1 == 5.42 && $6 == 0 && $7 <= 100 ? $2 : NaN):3:4 with yerrorbars pt 5 ps 1.2 \
         lc rgb "#d62728" title sprintf("N = 5.42 (%d points)", n542), \
       src every ::1 using ($1 == 5.42 && $6 == 1 ? $2 : NaN):3:4 with yerrorbars pt 4 ps 1.2 lc rgb "#d62728" \
         notitle, \
       src every ::1 using ($1 == 5.42 && $6 == 0 && $7 > 100 ? $2 : NaN):3:4 with yerrorbars pt 13 ps 1.5 \
         lc rgb "#d62728" notitle, \
       NaN with points pt 4 ps 1.2 lc rgb "#555555" title "open: fewer than 3 wavelengths in the box (not judged)", \
       (wide > 100 ? NaN : 1/0) with points pt 13 ps 1.5 lc rgb "#555555" \
         title (wide > 100 ? sprintf("diamond: in L = %g D, superseding L = 100 D", wide) : ""), \
       marks every ::1 using ((strcol(1) eq "a" || strcol(1) eq "b") && strcol(24) eq "yes" ? $3 : NaN):10 \
         with points pt 6 ps 2.5 lw 2 lc rgb "black" title "Figure 1 (a), (b): N = 5.42"
  unset output
}
print "wrote ".out.".png"
