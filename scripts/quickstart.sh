#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install dependencies, build (Release), run the demo scene
# (a 2 mm water droplet hitting a steam-generator-sized tube, apps/scenes/impact_on_tube.yaml), draw
# its pictures and time series, and print where they are. Another scene: scripts/quickstart.sh SCENE.yaml
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-apps/scenes/impact_on_tube.yaml}
scripts/install-deps.sh
cmake --preset release -DPFSPH_BUILD_TESTS=OFF
cmake --build --preset release -j"$(nproc)"
build/release/apps/pfsph run "$scene" -o out/quickstart
name=$(sed -n 's/^name:[[:space:]]*//p' "$scene" | head -n1)
build/release/apps/pfsph render "out/quickstart/$name.h5"
build/release/apps/pfsph plot "out/quickstart/${name}_series.csv"
echo "quickstart: pictures in $(pwd)/out/quickstart/pictures/ (${name}_sequence.png: the run in frames),"
echo "quickstart: time series $(pwd)/out/quickstart/${name}_series.png, ParaView: $(pwd)/out/quickstart/$name.xmf"
