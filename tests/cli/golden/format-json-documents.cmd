# --format json is accepted by every command that prints a JSON document (its only format);
# each document is the same as without the option.
printf "0,0\n1,1\n2,0\n3,2\n" > $TMP/p.csv
splinekit interpolate --method cubic --function $TMP/p.csv --format json -o $TMP/a.json
splinekit interpolate --method cubic --function $TMP/p.csv -o $TMP/b.json
cmp $TMP/a.json $TMP/b.json && echo interpolate same
splinekit fit --function --degree 1 --knots 0,0,3,3 $TMP/p.csv --format json | splinekit eval - --at 1.5 --format csv
splinekit elevate examples/data/bspline_clamped.json --format json | splinekit eval - --at 1.5 --format csv
splinekit insert-knot examples/data/bspline_clamped.json --at 1.5 --format json | splinekit eval - --at 1.5 --format csv
splinekit split examples/data/bspline_clamped.json --at 1.5 --format json | head -c 1; echo
splinekit bench --workload W1 --list --format json | head -n 1 | head -c 1; echo
