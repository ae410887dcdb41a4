#!/usr/bin/env bash
# Seeds for the load-path fuzzer, made by the project's own tools (never committed):
#   make_seed_corpus.sh UNTANGLE_CLI OUT_DIR
# A generated character, poses walked by make-poses, motions from unfold and interpolate (they carry
# animations, so the animation reader gets fed), the same as .gltf text, and the committed assets.
set -euo pipefail
cli="${1:?usage: make_seed_corpus.sh UNTANGLE_CLI OUT_DIR}"
out="${2:?usage: make_seed_corpus.sh UNTANGLE_CLI OUT_DIR}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

# One scripted pose (poses.txt's format), short enough that make-poses walks it in seconds.
cat >"$work/script.txt" <<'SCRIPT'
pose ankles_crossed Standing, the left shin crossed in front of the right
stage LeftUpLeg -35 0 0  LeftLeg 40 0 0
stage LeftUpLeg -35 0 -30
stage LeftUpLeg 0 0 -30  LeftLeg 10 0 0
SCRIPT

poses="$root/assets/poses"
"$cli" make-character -o "$out/character.glb" >/dev/null
"$cli" make-poses "$out/character.glb" "$work/script.txt" -o "$work/poses" >/dev/null
cp "$work"/poses/*.glb "$out/" 2>/dev/null || true
# Few frames (--fps 5): the animation reader sees every kind of key, the seed stays small.
"$cli" unfold "$poses/ankles_crossed.glb" --fps 5 -o "$out/unfold.glb" >/dev/null
"$cli" unfold "$poses/ankles_crossed.glb" --fps 5 -o "$out/unfold.gltf" >/dev/null
"$cli" interpolate "$poses/ankles_crossed.glb" "$poses/ankles_crossed_right.glb" --fps 5 -o "$out/interpolate.glb" >/dev/null
install -m 644 "$poses/hands_behind_back.glb" "$out/"
# The benchmark's real rig (another exporter's layout), when ../shared is beside the clone.
if [ -f "$root/../shared/bench/rig.glb" ]; then install -m 644 "$root/../shared/bench/rig.glb" "$out/bench_rig.glb"; fi
echo "seed corpus: $(ls "$out" | wc -l) files in $out"
