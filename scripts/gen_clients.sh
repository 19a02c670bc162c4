#!/usr/bin/env bash
# Regenerates the API contract and both clients from the service, in one go:
#   openapi.json                    scripts/export_openapi.py (the app's own document)
#   clients/python/inkmesh_client/  openapi-python-client 0.29 (config: clients/python/generator.yaml)
#   clients/typescript/src/generated/  @hey-api/openapi-ts 0.95.0 (config: clients/typescript/openapi-ts.config.js)
#
#   bash scripts/gen_clients.sh           # rewrite them
#   bash scripts/gen_clients.sh --check   # regenerate into a scratch copy; exit 1 if anything differs
#
# Needs the .venv (scripts/setup.sh) and Node 20 with npm; installs the generator's npm
# packages in clients/typescript (npm ci) when they are missing.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
check=0
[ "${1:-}" = "--check" ] && check=1

export PATH="$root/.venv/bin:$PATH"   # ruff, the Python generator's post hook, lives in the venv
bash scripts/setup_node.sh
if [ ! -d clients/typescript/node_modules/@hey-api/openapi-ts ] \
   || [ clients/typescript/package-lock.json -nt clients/typescript/node_modules/.package-lock.json ]; then
    (cd clients/typescript && npm ci --no-audit --no-fund --ignore-scripts --loglevel=error)
fi

# Generate into $out: a fresh tree laid out as the repository is (openapi.json at its root).
generate() {
    local out=$1
    .venv/bin/python scripts/export_openapi.py --out "$out/openapi.json"
    rm -rf "$out/clients/python/inkmesh_client"
    mkdir -p "$out/clients/python"
    (cd "$out/clients/python" && RUFF_NO_CACHE=true openapi-python-client generate --meta none \
        --path "$out/openapi.json" --config "$root/clients/python/generator.yaml" \
        --output-path inkmesh_client --overwrite >/dev/null)
    touch "$out/clients/python/inkmesh_client/py.typed"   # PEP 561: the package is typed
    if [ "$out" != "$root" ]; then
        mkdir -p "$out/clients/typescript"
        cp clients/typescript/openapi-ts.config.js clients/typescript/tsconfig.json "$out/clients/typescript/"
        ln -sfn "$root/clients/typescript/node_modules" "$out/clients/typescript/node_modules"
    fi
    rm -rf "$out/clients/typescript/src/generated"
    (cd "$out/clients/typescript" && ./node_modules/.bin/openapi-ts >/dev/null)
}

if [ $check -eq 0 ]; then
    generate "$root"
    echo "gen_clients: openapi.json, clients/python/inkmesh_client, clients/typescript/src/generated written"
    exit 0
fi

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
generate "$scratch"
status=0
for path in openapi.json clients/python/inkmesh_client clients/typescript/src/generated; do
    if ! diff -r -q -x __pycache__ "$path" "$scratch/$path" >/dev/null 2>&1; then
        echo "gen_clients --check: $path differs from what the service generates:" >&2
        diff -r -u -x __pycache__ "$path" "$scratch/$path" | head -40 >&2 || true
        status=1
    fi
done
[ $status -eq 0 ] || echo "run: bash scripts/gen_clients.sh (and commit the result)" >&2
exit $status
