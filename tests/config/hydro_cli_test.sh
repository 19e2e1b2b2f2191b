#!/usr/bin/env bash
# `shipsim hydro` end to end: re-imports the shipped VERES files (config/hydro/s175_veres.re1/.re2/.re8, copies of
# MSS HYDRO/vessels_shipx/s175) with the command config/hydro/README.md gives and compares the result with the
# shipped config/hydro/s175_veres.nc value for value (ncdump at 17 digits: the shipped file is reproducible);
# `info` and `check` on the shipped databases; bad input exits 2 naming the file.
set -euo pipefail
bin=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
hydro=$root/config/hydro
source="Fossen's Marine Systems Simulator (github.com/cybergalactic/MSS), HYDRO/vessels_shipx/s175/input.re1, .re2, .re8, commit 736a3d128ccd5ecb3736eba231bbf046de7bdafa, MIT licence (config/hydro/LICENSE.MSS); computed by ShipX/VERES 4.02.3 (SINTEF Ocean)"
grep -qF -- "--source \"$source\"" "$hydro/README.md" || fail "README's import command has another --source"

grep -q "import-veres" <<<"$("$bin" hydro --help)" || fail "hydro --help lists import-veres"
set +e; "$bin" hydro >/dev/null 2>&1; rc=$?; set -e
[[ $rc -eq 2 ]] || fail "hydro without a subcommand exit $rc"

# re-import (from the directory, as the README does: the provenance names the files by their base names)
(cd "$hydro" && "$bin" hydro import-veres --re1 s175_veres.re1 --re2 s175_veres.re2 --re8 s175_veres.re8 \
   -o "$tmp/s175_veres.nc" --source "$source") 2> "$tmp/import.err" || { cat "$tmp/import.err"; fail "import-veres"; }
grep -q "36 directions, 36 frequencies" "$tmp/import.err" || fail "import-veres summary"
ncdump -p 17,17 "$tmp/s175_veres.nc" | tail -n +2 > "$tmp/new.cdl"
ncdump -p 17,17 "$hydro/s175_veres.nc" | tail -n +2 > "$tmp/shipped.cdl"
cmp -s "$tmp/new.cdl" "$tmp/shipped.cdl" || { diff "$tmp/new.cdl" "$tmp/shipped.cdl" | head -20; fail "re-import differs from config/hydro/s175_veres.nc"; }

# info and check
"$bin" hydro info "$hydro/s175_veres.nc" > "$tmp/info.txt"
grep -q "forward_speed: 5 values, 0 .. 10.2889 m/s" "$tmp/info.txt" || fail "info: speeds"
grep -q "wave_direction: 36 values, 0 .. 350 deg" "$tmp/info.txt" || fail "info: directions"
grep -q "drift_force: present (X, Y, N known)" "$tmp/info.txt" || fail "info: drift"
grep -q "provenance: ShipX/VERES Version 4.02.3" "$tmp/info.txt" || fail "info: provenance"
"$bin" hydro info "$hydro/s175_capytaine_bem.nc" > "$tmp/bem.txt"
grep -q "added_mass, radiation_damping: present" "$tmp/bem.txt" || fail "info: BEM radiation"
grep -q "drift_force: absent" "$tmp/bem.txt" || fail "info: BEM has no drift"
"$bin" hydro check "$hydro/s175_veres.nc" "$hydro/s175_capytaine_bem.nc" 2> "$tmp/check.err" || fail "check shipped"
grep -q "2 file(s) valid" "$tmp/check.err" || fail "check summary"

# bad input: exit 2, the file named
echo "not netcdf" > "$tmp/bad.nc"
set +e; "$bin" hydro check "$tmp/bad.nc" 2> "$tmp/bad.err"; rc=$?; set -e
[[ $rc -eq 2 ]] || fail "check of a text file exit $rc"
grep -q "$tmp/bad.nc:0: not a readable NetCDF file" "$tmp/bad.err" || { cat "$tmp/bad.err"; fail "check message"; }
set +e; "$bin" hydro import-veres --re1 "$tmp/none.re1" -o "$tmp/x.nc" 2> "$tmp/imp.err"; rc=$?; set -e
[[ $rc -eq 2 ]] || fail "import of a missing file exit $rc"
grep -q "none.re1: cannot open" "$tmp/imp.err" || fail "import message"
echo "hydro cli ok"
