#!/usr/bin/env bash
# cmake --install puts LAMMPS, the plugin, docs, potentials and examples under a prefix; the
# installed lmp-sphdem lists the SPHDEM styles and runs an example deck.
set -euo pipefail
build=$1
prefix=$build/test-install
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > "$build/test-install.log"
styles=$(echo "plugin list" | "$prefix/bin/lmp-sphdem" -nocite -log none | grep -c "style plugin")
echo "installed lmp-sphdem lists $styles SPHDEM styles"
work=$(mktemp -d)
cd "$work"
"$prefix/bin/lmp-sphdem" -in "$prefix/share/sphdem/examples/taylor_green/in.taylor_green" \
    -var N 16 -var tend 1e-2 -log none -screen none
ok=0
[ "$styles" -ge 6 ] && [ -s ke.dat ] && [ -d "$prefix/share/sphdem/doc" ] && \
  [ -f "$prefix/share/sphdem/potentials/rock_lattice.dem" ] && ok=1
rm -rf "$work"
if [ $ok = 1 ]; then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; exit 1; fi
