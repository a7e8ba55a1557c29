#!/usr/bin/env bash
# Checks that cargo resolves the same features for every dependency whichever workspace package a
# command names (`cargo run -p glider`, `cargo test --workspace`, pack-fmu's `cargo build -p
# glider-ocean --lib`, ...), so that no dependency is compiled twice with two feature sets. The
# crate workspace-hack (cargo-hakari) is what makes this so; this check needs only cargo tree.
# Prints each package whose view differs, with the crates and features, and exits 1.
set -euo pipefail
cd "$(dirname "$0")/../.."
triple=$(rustc -vV | sed -n 's/^host: //p')
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
tree() {
  cargo tree "$@" --prefix none --format '{p}|{f}' -e normal,build,dev --target "$triple" 2>/dev/null
}
tree --workspace >"$dir/workspace"
packages=$(cargo metadata --no-deps --format-version 1 | python3 -c 'import json,sys; print(" ".join(p["name"] for p in json.load(sys.stdin)["packages"]))')
for p in $packages; do
  tree -p "$p" >"$dir/$p"
done
python3 - "$dir" $packages <<'PY'
import sys
d, packages = sys.argv[1], sys.argv[2:]
def load(name):
    feats = {}
    for line in open(f"{d}/{name}"):
        if "|" not in line:
            continue
        p, f = line.strip().replace(" (*)", "").replace(" (proc-macro)", "").split("|", 1)
        key = " ".join(p.split(" ")[:2])
        feats.setdefault(key, set()).update(x for x in f.split(",") if x)
    return feats
ws = load("workspace")
bad = []
for p in packages:
    for crate, f in sorted(load(p).items()):
        if crate in ws and ws[crate] != f:
            bad.append(f"  cargo ... -p {p}: {crate} with features {sorted(f)}, the workspace with {sorted(ws[crate])}")
if bad:
    print("dependencies resolved with other features than the workspace's (each would be compiled twice):")
    print("\n".join(bad))
    print("regenerate the crate workspace-hack: cargo install cargo-hakari; cargo hakari generate; cargo hakari manage-deps")
    sys.exit(1)
print(f"features unified: {len(packages)} packages see each of {len(ws)} dependencies with the workspace's features")
PY
