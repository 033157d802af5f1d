#!/usr/bin/env bash
# Sets up, builds and starts the main job: the README's first command.
# With a display: the studio on the construction example. Without one: says so and runs the
# headless equivalent, the thesis's 4-robot construction experiment on the command line.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
bin=build/bin
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && -x $bin/bebal-studio ]]; then
  exec "$bin/bebal-studio" examples/construction/construction-4.exp
fi
echo "start: no display found: running the headless equivalent (bebal evolve, 4-robot construction experiment)"
exec "$bin/bebal" evolve -e examples/construction/construction-4.exp
