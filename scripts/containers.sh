#!/usr/bin/env bash
# Builds tcap's container images with Podman and deploys the synthetic 8-camera rig from them,
# twice: from the rendered compose file (podman-compose: the services on the compose file's
# Podman network, DDS over unicast between the containers, peers by service name) and from
# the rendered Kubernetes manifests (podman kube play: host networking). Each time it reads
# fusion's summary and fails unless every frame was produced; then the same rig runs as
# processes on this machine (tcap cluster) for the latency baseline. Must run as root.
#   bash scripts/containers.sh [--frames N] [--source] [--skip-kube] [--skip-compose]
#     --frames N   frames of the rig (default: the config's 300); CI runs fewer
#     --source     compile tcap inside the images' build stage (slow) instead of copying
#                  build/bin of this machine (scripts/build.sh) into them
# Needs podman, podman-compose, runc and debootstrap (bash scripts/setup.sh --containers),
# and for the default host binaries build/bin and build/models (scripts/build.sh,
# scripts/fetch_models.sh + tcap models import, as scripts/test.sh does).
# Writes build/containers/: staged build contexts, rendered files, each run's outputs and
# report.txt (image sizes, build times, frames, latency).
set -euo pipefail
cd "$(dirname "$0")/.."
frames=300 source=0 compose=1 kube=1
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames="$2"; shift 2 ;;
    --source) source=1; shift ;;
    --skip-kube) kube=0; shift ;;
    --skip-compose) compose=0; shift ;;
    *) echo "containers: unknown argument $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
# This machine's Podman needs runc, cgroupfs and no default ulimits (docker/podman/containers.conf).
export CONTAINERS_CONF="${CONTAINERS_CONF:-$PWD/docker/podman/containers.conf}"
work=build/containers
mkdir -p "$work"
report="$work/report.txt"
: >"$report"
note() { echo "containers: $*" | tee -a "$report"; }
seconds_since() { echo $(($(date +%s) - $1)); }
# The edges' common start (ns since the epoch), far enough ahead for every container to be up:
# Podman starts them one after another.
start_ns() { echo $((($(date +%s) + 10 + 2 * 9) * 1000000000)); }

# debian:12 from the apt source this machine uses (no registry needed).
make_base_image() {
  if podman image exists debian:12; then return; fi
  local t0 root mirror
  t0=$(date +%s) root="$(mktemp -d)"
  mirror="$(sed -n 's/^URIs: *\(http[^ ]*debian\)$/\1/p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -1)"
  debootstrap --variant=minbase bookworm "$root" "${mirror:-http://deb.debian.org/debian}" >"$work/debootstrap.log"
  # The machine's own sources (updates and security too), so images get its package versions.
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    cp /etc/apt/sources.list.d/debian.sources "$root/etc/apt/sources.list.d/" && rm -f "$root/etc/apt/sources.list"
  fi
  rm -rf "$root"/var/cache/apt/archives/*.deb "$root"/var/lib/apt/lists/*
  tar -C "$root" -c . | podman import --change "ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin" \
    --change 'CMD ["/bin/bash"]' - localhost/debian:12 >/dev/null
  rm -rf "$root"
  note "base image debian:12 (debootstrap minbase + import) $(seconds_since "$t0") s"
}

# The build context of a host-binaries image: the repository paths its Dockerfile copies.
stage() {  # stage NAME BINARY...: the binaries and their package list (the caller adds the rest)
  local ctx="$work/$1"; shift
  rm -rf "$ctx" && mkdir -p "$ctx/build/bin" "$ctx/docker"
  cp docker/dpkg-slim.cfg "$ctx/docker/"
  for b in "$@"; do cp "build/bin/$b" "$ctx/build/bin/"; done
  bash scripts/runtime_packages.sh "${@/#/build/bin/}" >"$ctx/build/runtime-packages.txt"
}

build_image() {  # build_image ROLE CONTEXT ARGS...
  local role="$1" ctx="$2" t0; shift 2
  t0=$(date +%s)
  podman build --network host "$@" -f "docker/Dockerfile.$role" -t "tcap-$role:latest" "$ctx" >"$work/build-$role.log" 2>&1 ||
    { tail -30 "$work/build-$role.log" >&2; echo "containers: building tcap-$role failed (log: $work/build-$role.log)" >&2; exit 1; }
  note "image tcap-$role: built in $(seconds_since "$t0") s, $(podman image inspect --format '{{.Size}}' "tcap-$role:latest" | awk '{printf "%.0f MB", $1 / 1e6}')"
}

build_images() {
  if [ "$source" = 1 ]; then
    for role in edge fusion; do build_image "$role" . ; done
  else
    local three=build/npm/node_modules/three
    [ -d build/models ] && [ -f "$three/build/three.module.js" ] ||
      { echo "containers: build/models or $three is missing: run scripts/fetch_models.sh and tcap models import" >&2; exit 1; }
    stage edge tcap-edge tcap-edge-sim
    cp -a build/models "$work/edge/build/models"
    stage fusion tcap-fusion tcap-fusion-sim
    mkdir -p "$work/fusion/$three/build" "$work/fusion/$three/examples/jsm/controls"
    cp "$three"/build/three.{module,core}.js "$work/fusion/$three/build/"
    cp "$three/examples/jsm/controls/OrbitControls.js" "$work/fusion/$three/examples/jsm/controls/"
    for role in edge fusion; do build_image "$role" "$work/$role" --build-arg TCAP_BINARIES=host; done
  fi
  rm -rf "$work/prometheus" && mkdir -p "$work/prometheus/docker"
  cp docker/dpkg-slim.cfg docker/prometheus.yml "$work/prometheus/docker/"
  build_image prometheus "$work/prometheus"
  podman image prune -f >/dev/null  # the staged-binaries stages (the final images keep their layers)
}

# Every binary of the node images finds its libraries and starts (the product nodes too,
# which the synthetic rig does not run).
check_images() {
  local role missing
  for role in edge fusion; do
    missing="$(podman run --rm --entrypoint /bin/sh "tcap-$role:latest" -c 'ldd /opt/tcap/bin/* | grep "not found" || true')"
    [ -z "$missing" ] || { echo "containers: tcap-$role lacks libraries: $missing" >&2; exit 1; }
    for bin in "tcap-$role" "tcap-$role-sim"; do
      podman run --rm --entrypoint "/opt/tcap/bin/$bin" "tcap-$role:latest" --help >/dev/null ||
        { echo "containers: $bin does not start in tcap-$role" >&2; exit 1; }
    done
  done
  note "images: every node binary resolves its libraries and starts (as uid $(podman run --rm --entrypoint /usr/bin/id tcap-edge:latest -u))"
}

# The rig's config with the frame count asked for; `hosts` maps every host to this machine.
metrics_token() { head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n'; }

config() {  # config NAME [localhost]
  local out="$work/config-$1.yaml"
  sed "s/^frames: .*/frames: $frames/" orchestration/configs/synthetic-8.yaml >"$out"
  if [ "${2:-}" = localhost ]; then sed -i 's/capture-[ab]/localhost/g' "$out"; fi
  echo "$out"
}

# Fails unless fusion's summary in DIR counts every frame (with "baseline": only reports);
# adds its latency to the report.
check_run() {  # check_run LABEL DIR [baseline]
  python3 - "$1" "$2" "$frames" "${3:-}" <<'EOF' | tee -a "$report"
import json, os, sys
label, out, frames, baseline = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4] == "baseline"
s = json.load(open(os.path.join(out, "fusion_summary.json")))
skeletons = len(os.listdir(os.path.join(out, "keypoints3d")))
print(f"{label}: frames {s['frames']}/{frames} ({s['complete_frames']} complete, {s['views_missing']} of "
      f"{s['views_expected']} views missing), keypoints3d files {skeletons}, capture-to-skeletons "
      f"p50 {s['end_to_end_p50_ms']:.2f} ms p99 {s['end_to_end_p99_ms']:.2f} ms")
if (s["frames"] != frames or skeletons != frames) and not baseline:
    sys.exit(f"containers: {label} produced {s['frames']} frames ({skeletons} skeleton files), expected {frames}")
EOF
}

run_compose() {
  local file="$work/compose.yaml" project=tcap-synthetic-8 out="$work/compose-out" t0
  build/bin/tcap cluster --config "$(config compose)" render --compose >"$file"
  local pc=(podman-compose -p "$project" -f "$file")  # 1.0.3 ignores the file's name:
  "${pc[@]}" down -v >/dev/null 2>&1 || true
  # The DDS peers find each other by service name, which a CNI network (Podman 4.3's default
  # backend on Debian 12) resolves only with the dnsname plugin; a network left from a run
  # before it was installed resolves nothing, so it is made afresh.
  [ "$(podman info --format '{{.Host.NetworkBackend}}' 2>/dev/null)" != cni ] || [ -x /usr/lib/cni/dnsname ] || {
    echo "containers: the CNI dnsname plugin is missing: compose service names would not resolve" \
      "(bash scripts/setup.sh --containers installs golang-github-containernetworking-plugin-dnsname)" >&2
    failed+=(compose-dns)
    return 0  # recorded; a second run would fail the same way
  }
  podman network rm -f "${project}_default" >/dev/null 2>&1 || true
  # The metrics token the rendered file reads as a secret (fusion's --metrics-token-file, Prometheus).
  mkdir -p "$work/secrets" && metrics_token >"$work/secrets/metrics_token"
  t0=$(date +%s)
  TCAP_START_NS="$(start_ns)" "${pc[@]}" up -d >"$work/compose-up.log" 2>&1
  podman wait "${project}_fusion_1" >/dev/null
  local volume
  volume="$(podman volume inspect --format '{{.Mountpoint}}' "${project}_tcap-out")"
  rm -rf "$out" && cp -a "$volume" "$out"
  # Prometheus scraped fusion: the `up` series of the tcap job reached 1.
  local up
  up="$(python3 -c 'import json, urllib.request; r = json.load(urllib.request.urlopen(
"http://127.0.0.1:9090/api/v1/query?query=max_over_time(up%7Bjob%3D%22tcap%22%7D%5B10m%5D)", timeout=5))
print(r["data"]["result"][0]["value"][1] if r["data"]["result"] else 0)' 2>/dev/null || echo unreachable)"
  for c in fusion edge-0; do podman logs "${project}_${c}_1" >"$out/$c.log" 2>&1 || true; done
  "${pc[@]}" down -v >/dev/null 2>&1
  note "compose (podman-compose, Podman network, DDS unicast by service name): $(seconds_since "$t0") s, prometheus up=$up"
  [ "$up" = 1 ] || { echo "containers: Prometheus did not scrape fusion (up=$up)" >&2; failed+=(prometheus); }
  check_run compose "$out"
}

# Takes the Kubernetes rig down. Podman 4.3's kube down stops at the first pod it cannot
# find, and a Deployment may re-create a finished pod while it is torn down (left "Created",
# it then blocks the next kube play by its name): what is left goes by name.
remove_kube_pods() {
  podman kube down "$1" >/dev/null 2>&1 || true
  podman pod ps -q --filter name='^tcap-synthetic-8-' | xargs -r podman pod rm -f >/dev/null 2>&1 || true
}

run_kube() {
  local file="$work/kubernetes.yaml" dir=/var/lib/tcap/synthetic-8 out="$work/kube-out" t0
  local cfg
  cfg="$(config kube localhost)"
  sed -i 's/^  metrics:.*/  metrics: ""/' "$cfg"  # off: no metrics Secret (see below)
  build/bin/tcap cluster --config "$cfg" render --kubernetes >"$file"
  remove_kube_pods "$file"
  rm -rf "$dir" && mkdir -p "$dir" && chown 10001 "$dir"  # the hostPath the pods write as uid 10001
  t0=$(date +%s)
  printf 'apiVersion: v1\nkind: ConfigMap\nmetadata: {name: tcap-synthetic-8-start}\ndata: {start_ns: "%s"}\n' \
    "$(start_ns)" >"$work/kubernetes-start.yaml"
  # Without metrics: Podman 4.3's kube play panics on a Secret volume (the metrics token), and
  # the compose run already checks the scrape.
  cp "$file" "$work/kubernetes-play.yaml"
  podman kube play --configmap "$work/kubernetes-start.yaml" "$work/kubernetes-play.yaml" >"$work/kube-play.log" 2>&1 || {
    tail -3 "$work/kube-play.log" >&2
    echo "containers: podman kube play failed (log: $work/kube-play.log)" >&2
    remove_kube_pods "$work/kubernetes-play.yaml"
    return 1
  }
  # Deployments restart finished pods: take fusion's outputs as soon as its summary is whole.
  until python3 -c "import json; json.load(open('$dir/fusion_summary.json'))" 2>/dev/null; do
    [ $(($(date +%s) - t0)) -lt $((60 + frames)) ] || { echo "containers: kube rig wrote no summary" >&2; exit 1; }
    sleep 0.5
  done
  rm -rf "$out" && cp -a "$dir" "$out"
  podman logs tcap-synthetic-8-fusion-pod-0-fusion >"$out/fusion.log" 2>&1 || true
  remove_kube_pods "$work/kubernetes-play.yaml"
  note "kubernetes (podman kube play, host network, DDS unicast to localhost): $(seconds_since "$t0") s"
  check_run kube "$out"
}

run_host() {
  local out="$work/host-out" t0
  t0=$(date +%s)
  rm -rf "$out"
  # The baseline's edges start 6 s after launch (tcap cluster): on a loaded machine the
  # first frames can be gone before they are up, which is the host tooling's, not the images'.
  build/bin/tcap cluster --config "$(config host)" --out "$out" >"$work/host-run.log" 2>&1 || true
  note "host processes (tcap cluster, DDS loopback): $(seconds_since "$t0") s"
  check_run host "$out" baseline
}

# A run that stops half-way leaves no containers behind.
cleanup() {
  if [ -f "$work/compose.yaml" ]; then podman-compose -p tcap-synthetic-8 -f "$work/compose.yaml" down -v >/dev/null 2>&1 || true; fi
  if [ -f "$work/kubernetes-play.yaml" ]; then remove_kube_pods "$work/kubernetes-play.yaml"; fi
  return 0
}
trap cleanup EXIT
failed=()  # the deployments that failed: the others still run, for the whole report
make_base_image
build_images
check_images
# A live rig's fusion drops frames when starved of CPU (tcap cluster on the host too), so a
# deployment that missed frames gets one more run before it counts as failed.
deploy() {  # deploy NAME FUNCTION
  "$2" && return
  note "$1 missed frames; running it once more"
  "$2" || failed+=("$1")
}
if [ "$compose" = 1 ]; then deploy compose run_compose; fi
if [ "$kube" = 1 ]; then deploy kubernetes run_kube; fi
run_host
if [ ${#failed[@]} -gt 0 ]; then
  echo "containers: FAILED: ${failed[*]}; report: $report" >&2
  exit 1
fi
echo "containers: all runs produced every frame; report: $report"
