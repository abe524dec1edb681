#!/usr/bin/env bash
# Serves the page (tools/web/build.sh's folder) on http://127.0.0.1:PORT/ with the headers that
# make it cross-origin isolated (COOP same-origin, COEP require-corp), so that the browser
# allows SharedArrayBuffer and the page uses the pthreads module (docs/web.md):
#   tools/web/serve.sh [DIR] [PORT]        (default build-web/site, 8000)
set -euo pipefail
cd "$(dirname "$0")/../.."
dir=${1:-build-web/site}
port=${2:-8000}
[ -f "$dir/index.html" ] || { echo "serve.sh: $dir/index.html is missing: run tools/web/build.sh first" >&2; exit 1; }
exec python3 - "$dir" "$port" <<'PY'
import functools, http.server, sys

class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, '.wasm': 'application/wasm',
                      '.js': 'text/javascript'}

    def end_headers(self):
        self.send_header('Cross-Origin-Opener-Policy', 'same-origin')
        self.send_header('Cross-Origin-Embedder-Policy', 'require-corp')
        self.send_header('Cache-Control', 'no-cache')
        super().end_headers()

    def log_message(self, *args):
        pass

directory, port = sys.argv[1], int(sys.argv[2])
server = http.server.ThreadingHTTPServer(('127.0.0.1', port), functools.partial(Handler, directory=directory))
print(f'serve.sh: http://127.0.0.1:{port}/ (Ctrl-C stops)', flush=True)
server.serve_forever()
PY
