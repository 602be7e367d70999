# Plots of the conditioning study (bench/precision_vs_size.sh plot; run in bench/results).
# Input: precision_vs_size.csv (surface,faces,bits,rounding_error,discretisation_error,
# kappa_laplacian,kappa_extraction,sensitivity,seconds). Output: PNG files in the same directory.
set datafile separator ","
set terminal pngcairo size 1000,700 enhanced font "DejaVu Sans,11"
set logscale xy
set grid
set key outside right top
set format y "10^{%L}"
set format x "10^{%L}"
csv = "precision_vs_size.csv"
precisions = "24 53 64 113 128 256 512"
names = "MPFR-24(float) double long-double float128 MPFR-128 MPFR-256 MPFR-512"
rows(s, b) = sprintf("< awk -F, '$1==\"%s\" && $3==%s && $4!=\"nan\"' %s", s, b, csv)
first_of_size(s) = sprintf("< awk -F, '$1==\"%s\" && $5!=\"nan\" && !seen[$2]++' %s", s, csv)

set output "precision_error_torus.png"
set title "Torus of revolution (R=2, r=1): rounding error of Ω_T vs discretisation error |τ − i/√3|"
set xlabel "faces"
set ylabel "max|Ω_T − Ω_{ref}| / max|Ω_{ref}|"
plot for [k=1:words(precisions)] rows("torus", word(precisions, k)) using 2:4 with linespoints \
       lw 1.5 title word(names, k), \
     first_of_size("torus") using 2:5 with linespoints lw 3 lc rgb "black" dt 2 pt 7 \
       title "discretisation |τ_{ref} − τ_{exact}|"

set output "precision_error_genus3.png"
set title "genus\\_surface(3, res): rounding error vs successive-refinement distance"
set ylabel "relative error"
plot for [k=1:words(precisions)] rows("genus3", word(precisions, k)) using 2:4 with linespoints \
       lw 1.5 title word(names, k), \
     first_of_size("genus3") using 2:5 with linespoints lw 3 lc rgb "black" dt 2 pt 7 \
       title "discretisation d(Ω_{res-prev}, Ω_{res})"

# Rounding error against precision, for the largest mesh of each family and the sliver mesh:
# the slope is 2^-bits, the offset grows with the conditioning.
set output "precision_error_vs_bits.png"
set title "Rounding error against precision (largest meshes, and the sliver mesh)"
set logscale x 2
set format x "%g"
set xlabel "bits of T"
set ylabel "max|Ω_T − Ω_{ref}| / max|Ω_{ref}|"
largest(s) = sprintf("< awk -F, 'NR==FNR { if ($1==\"%s\" && $2+0>m) m=$2+0; next } $1==\"%s\" && $2+0==m && $4!=\"nan\"' %s %s", s, s, csv, csv)
plot largest("torus") using 3:4 with linespoints lw 2 title "torus (largest)", \
     largest("genus3") using 3:4 with linespoints lw 2 title "genus 3 (largest)", \
     largest("genus2") using 3:4 with linespoints lw 2 title "genus 2 (13.9k)", \
     largest("skull.obj") using 3:4 with linespoints lw 2 title "skull.obj (slivers, genus 2)", \
     2**(-x) with lines dt 3 lc rgb "gray" title "2^{-bits}"

set output "precision_time.png"
set title "Pipeline CPU time per precision (torus of revolution)"
set logscale xy
set format x "10^{%L}"
set format y "%g"
set xlabel "faces"
set ylabel "CPU seconds (geometry + solve + H + Ω)"
plot for [k=1:words(precisions)] rows("torus", word(precisions, k)) using 2:9 with linespoints \
       lw 1.5 title word(names, k), \
     rows("torus", "1024") using 2:9 with linespoints lw 1.5 title "MPFR-1024 (reference)"
