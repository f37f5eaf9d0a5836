# Figure 1 of Bizon et al. (1998): the height fields of the seven scenes, laid
# out as the paper's two rows  a b c d / e f g h.
#
#   gnuplot -e "data='data/fig1'; out='figures/fig1'" figures/fig1.gp
#
# Reads data/panel_X.field (gnuplot matrices: index 0 the last cycle, index 1 the
# cycle before, at the phase of strongest pattern; heights in D, mean removed)
# and data/summary.csv (one row per panel, written by `fig1 table`). Panel c is
# index 1 of panel_c.field and panel d its index 0: the hexagons one drive cycle
# apart. Each panel is titled with Gamma, f*, the measured lambda* = lambda/H,
# the pattern class and the period (summary.csv columns gamma, f_star,
# lambda_star, pattern, period; for a flat layer, which has no waves, its
# flight's period, layer_flight_period; "not settled" if settled = no). Grey
# scale per panel: its mean +- 2.5 standard deviations (below).
# A panel whose field is missing is an empty frame titled "not run". Writes
# out.png and out.pdf (pngcairo and pdfcairo; png if cairo is missing).

if (!exists("data")) data = 'data/fig1'
if (!exists("out")) out = 'figures/fig1'
set encoding utf8

readable(f) = int(system(sprintf("[ -r '%s' ] && echo 1 || echo 0", f)))
# Blocks in a gnuplot data file: one more than its pairs of consecutive blank lines.
blocks(f) = int(system(sprintf("awk 'BEGIN{n=1} /^[ \\t]*$/{b++; if (b==2) n++; next} {b=0} END{print n}' '%s'", f)))

letters = "a b c d e f g h"
sources = "a b c c e f g h"   # the run behind each panel
indices = "0 0 1 0 0 0 0 0"   # the matrix block of its .field file

summary = data.'/summary.csv'
have_summary = readable(summary) && int(system(sprintf("awk 'END{print NR}' '%s'", summary))) > 1

array FIELD[8]
array INDEX[8]
array TITLE[8]
set datafile separator ','
set datafile columnheaders
do for [i = 1:8] {
  L = word(letters, i)
  S = word(sources, i)
  FIELD[i] = data.'/panel_'.S.'.field'
  INDEX[i] = int(word(indices, i))
  if (!readable(FIELD[i]) || blocks(FIELD[i]) <= INDEX[i]) {
    FIELD[i] = ''
    TITLE[i] = sprintf("(%s) not run", L)
  } else {
    TITLE[i] = sprintf("(%s)\nno row in summary.csv", L)
    if (have_summary) {
      found = 0
      stats summary using (strcol('panel') eq S ? (found = 1, G = column('gamma'), F = column('f_star'), \
            LS = column('lambda_star'), PAT = strcol('pattern'), PER = strcol('period'), \
            FLIGHT = strcol('layer_flight_period'), SET = strcol('settled'), 0) : 0) nooutput
      if (found) {
        lam = (LS > 0 && LS < 1e6 && PAT ne 'flat') ? sprintf("λ* = %.2f", LS) : "λ* —"
        # A flat layer has no waves to follow: its period is its flight's.
        per = PAT eq 'flat' ? sprintf("flight %s", FLIGHT) : PER
        TITLE[i] = sprintf("(%s)  Γ = %.2f, f* = %.2f\n%s, %s, %s%s", L, G, F, lam, PAT, per, \
                           SET eq 'no' ? " (not settled)" : "")
      }
    }
  }
}
set datafile separator whitespace
set datafile nocolumnheaders

# Grey scale per panel: black to white over the field's mean +- 2.5 standard
# deviations (within its lowest and highest cells), which spans a standing wave
# (a sinusoid of amplitude A has deviation A / sqrt 2 or more) while the few
# cells of the heaps and troughs along the walls saturate instead of greying
# out the pattern; never over less than 2 h_floor (then centred on that range's
# middle), so that a flat layer (roughness ~0.06 D) stays an even grey instead
# of showing its noise at full contrast.
h_floor = 0.5
spread = 2.5
array LO[8]
array HI[8]
do for [i = 1:8] {
  LO[i] = -h_floor
  HI[i] = h_floor
  if (FIELD[i] ne '') {
    stats FIELD[i] matrix index INDEX[i] using 3 nooutput
    lo = STATS_mean - spread * STATS_stddev
    hi = STATS_mean + spread * STATS_stddev
    lo = lo < STATS_min ? STATS_min : lo
    hi = hi > STATS_max ? STATS_max : hi
    mid = 0.5 * (lo + hi)
    LO[i] = hi - lo >= 2 * h_floor ? lo : mid - h_floor
    HI[i] = hi - lo >= 2 * h_floor ? hi : mid + h_floor
  }
}

outdir = system(sprintf("dirname '%s'", out))
system(sprintf("mkdir -p '%s'", outdir))

set palette gray
unset colorbox
unset key
unset tics
set size square
set autoscale fix
set border lw 1

has_cairo_png = strstrt(GPVAL_TERMINALS, " pngcairo ") > 0
has_cairo_pdf = strstrt(GPVAL_TERMINALS, " pdfcairo ") > 0

do for [kind in "png pdf"] {
  if (kind eq "png") {
    if (has_cairo_png) { set terminal pngcairo size 1600,920 font "Sans,12" noenhanced } \
    else { set terminal png size 1600,920 noenhanced }
  } else {
    if (!has_cairo_pdf) { print "fig1.gp: no pdfcairo terminal; ".out.".pdf not written"; continue }
    set terminal pdfcairo size 13in,7.5in font "Sans,12" noenhanced
  }
  set output out.'.'.kind
  set multiplot layout 2,4 title "Height fields at the phase of strongest pattern (bright = high; ".data.")" \
      margins 0.01,0.99,0.02,0.88 spacing 0.02,0.10
  do for [i = 1:8] {
    set title TITLE[i]
    if (FIELD[i] eq '') {
      set xrange [0:1]
      set yrange [0:1]
      plot NaN
      set autoscale xy
      set autoscale fix
    } else {
      set cbrange [LO[i]:HI[i]]
      plot FIELD[i] matrix index INDEX[i] with image
    }
  }
  unset multiplot
  set output
  print "wrote ".out.'.'.kind
}
