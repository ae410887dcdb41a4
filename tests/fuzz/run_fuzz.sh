#!/usr/bin/env bash
# The load-path fuzzer for a bounded time (README.md, "Sanitizers and fuzzing"):
#   tests/fuzz/run_fuzz.sh SECONDS [more libFuzzer flags]
# Needs build-fuzz/ (cmake --preset fuzz && cmake --build --preset fuzz) and, for the seeds,
# build/untangle-cli (the default preset). The corpus grows in build-fuzz/corpus (seeded once by
# make_seed_corpus.sh, plus the committed regressions as read-only seeds); a crash, a hang past
# -timeout, a leak or memory past -rss_limit_mb is saved to build-fuzz/findings/ and the run exits
# non-zero, which fails CI.
set -euo pipefail
seconds="${1:?usage: run_fuzz.sh SECONDS [libFuzzer flags]}"
shift
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
fuzzer="$root/build-fuzz/tests/fuzz/untangle-fuzz-load"
corpus="$root/build-fuzz/corpus"
findings="$root/build-fuzz/findings"

# One input's load is milliseconds; 10 s is a hang (a FIFO opened, unbounded work), not a slow file.
timeout_seconds=10
# Far above any real character's load (the seeds take < 200 MB under ASan), far below the machine's.
rss_limit_mb=2048

[ -x "$fuzzer" ] || { echo "run_fuzz: $fuzzer is not built (cmake --preset fuzz && cmake --build --preset fuzz)" >&2; exit 2; }
if [ -z "$(ls -A "$corpus" 2>/dev/null)" ]; then
  "$root/tests/fuzz/make_seed_corpus.sh" "${UNTANGLE_CLI:-$root/build/untangle-cli}" "$corpus"
fi
mkdir -p "$findings"
"$fuzzer" -max_total_time="$seconds" -timeout="$timeout_seconds" -rss_limit_mb="$rss_limit_mb" \
  -dict="$root/tests/fuzz/gltf.dict" -artifact_prefix="$findings/" -print_final_stats=1 "$@" \
  "$corpus" "$root/tests/fuzz/regressions"
