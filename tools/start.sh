#!/usr/bin/env bash
# Sets up, builds and starts the main job: the README's first command.
# With a display: the studio on the construction example. Without one: says so and runs
# the headless equivalent on the command line.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
bin=build/bin
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && -x $bin/bebal-studio ]]; then
  exec "$bin/bebal-studio" examples/construction
fi
echo "start: no display (or no studio build yet): running the headless equivalent"
export QT_QPA_PLATFORM=offscreen
"$bin/bebal" validate examples/avoid/avoid.xml examples/avoid/avoid.var
