#!/usr/bin/env bash
# Builds the web page (preset wasm) and serves it on this machine only:
#   web/serve.sh [PORT]      then open http://127.0.0.1:PORT/ (default 8000)
# The folder it serves, build/wasm/site/, is the whole site: static files that any web server
# (GitHub Pages, for one) can publish as they are (docs/web.md).
set -euo pipefail
cd "$(dirname "$0")/.."
toolchains/install-deps.sh base wasm
cmake --preset wasm >/dev/null
cmake --build --preset wasm --target topogrid_site
port=${1:-8000}
echo "serving build/wasm/site on http://127.0.0.1:$port/ (Ctrl-C to stop)"
exec /usr/bin/python3 -m http.server --bind 127.0.0.1 --directory build/wasm/site "$port"
