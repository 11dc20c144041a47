#!/usr/bin/env bash
# Soak run: a synthetic rig runs for MINUTES under `tcap cluster`; every node's resident
# memory, fusion's queue depths and every reported stage's p99 latency are sampled every
# SOAK_INTERVAL seconds into OUT/soak.csv, and each series' slope is printed (least squares
# over the run after its first minute, so start-up allocations do not count). Exits 1 when
# fusion's steady memory (resident memory, with large blocks such as Cyclone's receive
# buffers counted at their full size: their pages are touched as they fill, which is no
# growth) grows faster than
# SOAK_LIMIT_KB_PER_MIN (hours of running must change nothing), 2 on a usage error or a run
# that did not start.
#   bash scripts/soak.sh [MINUTES (default 10)] [CAMERAS (default 12)]
# Environment: SOAK_PEOPLE (6), SOAK_FPS (15), SOAK_INTERVAL (10 s), SOAK_OUT (build/soak),
# SOAK_LIMIT_KB_PER_MIN (64: 0.6 MB over 10 minutes), TCAP_BIN_DIR (build/bin).
set -euo pipefail
cd "$(dirname "$0")/.."

minutes=${1:-10}
cameras=${2:-12}
people=${SOAK_PEOPLE:-6}
fps=${SOAK_FPS:-15}
interval=${SOAK_INTERVAL:-10}
out=$(realpath -m "${SOAK_OUT:-build/soak}")
limit=${SOAK_LIMIT_KB_PER_MIN:-64}
bin=${TCAP_BIN_DIR:-build/bin}
for v in "$minutes" "$cameras" "$people" "$fps" "$interval" "$limit"; do
  [[ "$v" =~ ^[0-9]+$ && "$v" -gt 0 ]] || { echo "soak: '$v' is not a positive whole number" >&2; exit 2; }
done
[ -x "$bin/tcap" ] || { echo "soak: $bin/tcap not found; build first (bash scripts/build.sh)" >&2; exit 2; }

frames=$((minutes * 60 * fps))
domain=$((100 + RANDOM % 100))
port=$((9500 + RANDOM % 400))
rm -rf "$out"
mkdir -p "$out"
config="$out/soak.yaml"
{
  echo "# Written by scripts/soak.sh"
  echo "name: soak-$cameras"
  echo "fps: $fps"
  echo "frames: $frames"
  echo "rig:"
  echo "  synthetic: {cameras: $cameras, people: $people, seed: 7}"
  echo "cameras:"
  for ((c = 0; c < cameras; ++c)); do echo "  - {id: \"$c\", host: localhost, source: {synthetic: true}}"; done
  echo "fusion:"
  echo "  host: localhost"
  echo "  metrics: 127.0.0.1:$port"
  echo "dds:"
  echo "  domain: $domain"
  echo "  config: loopback"
} > "$config"

echo "soak: $cameras cameras, $people people, $fps fps, $frames frames (~$minutes min); samples every ${interval}s -> $out/soak.csv"
"$bin/tcap" cluster --config "$config" --out "$out/run" > "$out/cluster.log" 2>&1 &
cluster=$!

# Prometheus text of fusion's endpoint, without curl (bash's /dev/tcp).
scrape() {
  (
    exec 3<>"/dev/tcp/127.0.0.1/$port" || exit 0
    printf 'GET /metrics HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n' >&3
    timeout 2 cat <&3
  ) 2>/dev/null || true
}

echo "t_s,series,value" > "$out/soak.csv"
start=$(date +%s)
while kill -0 "$cluster" 2>/dev/null; do
  t=$(($(date +%s) - start))
  for pid in $(pgrep -f -- "--summary $out/run/" || true); do
    cmd=$(tr '\0' ' ' < "/proc/$pid/cmdline" 2>/dev/null) || continue
    if [[ "$cmd" == *tcap-fusion* ]]; then node=fusion; else node="edge-$(sed -E 's/.*--camera ([^ ]+).*/\1/' <<< "$cmd")"; fi
    rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null) || continue
    [ -n "$rss" ] && echo "$t,rss_kb:$node,$rss" >> "$out/soak.csv"
    # Fusion's resident memory by mapping: heap (brk), anon (malloc arenas of the threads),
    # file (code, libraries), and blocks: anonymous mappings of 1 MiB or more outside the
    # 64 MiB-aligned arenas, i.e. large malloc blocks (Cyclone's receive buffers) and thread
    # stacks, whose pages are first touched as they fill (a receive buffer's high-water mark
    # rises over minutes). "steady" counts each block at its full size instead: flat for a
    # buffer allocated once, growing for one that keeps being reallocated larger (a measure
    # of growth, not of use: 8 MiB stacks count whole).
    if [[ "$node" == fusion ]]; then awk -v t="$t" '
      /^[0-9a-f]+-[0-9a-f]+ / {
        kind = $6 == "[heap]" ? "heap" : ($6 == "" ? "anon" : ($6 ~ /^\[/ ? "other" : "file"))
        start = substr($1, 1, index($1, "-") - 1)
        arena = substr(start, length(start) - 5) == "000000" && substr(start, length(start) - 6, 1) ~ /[048c]/
        writable = $2 ~ /^rw/ }
      /^Size:/ { size = $2; if (kind == "anon" && writable && size >= 1024 && !arena) kind = "blocks" }
      /^Rss:/ { kb[kind] += $2; steady += kind == "blocks" ? size : $2 }
      END { for (k in kb) print t ",rss_kb:fusion/" k "," kb[k]; print t ",steady_kb:fusion," steady }' \
      "/proc/$pid/smaps" >> "$out/soak.csv" 2>/dev/null || true; fi
  done
  scrape | awk -v t="$t" '
    /^tcap_node_queue_depth\{/ && /node="fusion/ { match($0, /queue="[^"]*"/); q = substr($0, RSTART + 7, RLENGTH - 8); print t ",queue:" q "," $NF }
    /^tcap_stage_latency_ms\{/ && /quantile="0.99"/ {
      match($0, /node="[^"]*"/); n = substr($0, RSTART + 6, RLENGTH - 7)
      match($0, /stage="[^"]*"/); s = substr($0, RSTART + 7, RLENGTH - 8)
      print t ",p99_ms:" n "/" s "," $NF }' >> "$out/soak.csv"
  sleep "$interval"
done
wait "$cluster" && rc=0 || rc=$?
tail -n 14 "$out/cluster.log"

# Slope per series over t >= 60 s (least squares), per minute.
awk -F, -v limit="$limit" '
  NR > 1 && $1 >= 60 { k = $2; n[k]++; st[k] += $1; sv[k] += $3; stt[k] += $1 * $1; stv[k] += $1 * $3
                       if (!(k in first)) first[k] = $3; last[k] = $3 }
  END {
    bad = 0
    for (k in n) {
      d = n[k] * stt[k] - st[k] * st[k]
      slope = d > 0 ? 60 * (n[k] * stv[k] - st[k] * sv[k]) / d : 0
      printf "%-40s %8d %12.1f %12.1f %14.2f\n", k, n[k], first[k], last[k], slope
      if (k == "steady_kb:fusion") { seen = 1; if (slope > limit) bad = 1 }
    }
    if (!seen) { print "soak: no fusion memory samples after the first minute (run too short?)"; exit 2 }
    if (bad) { printf "soak: FAIL: fusion steady memory grows faster than %d KB/min\n", limit; exit 1 }
    printf "soak: fusion steady memory slope within %d KB/min\n", limit
  }' "$out/soak.csv" > "$out/slopes.txt" && status=0 || status=$?
printf "%-40s %8s %12s %12s %14s\n" series samples first last slope/min
grep -v '^soak:' "$out/slopes.txt" | sort || true
grep '^soak:' "$out/slopes.txt" || true
echo "soak: cluster exit $rc; samples in $out/soak.csv"
exit "$status"
