#!/usr/bin/env bash
# Prints the Debian packages that hold the shared libraries the given binaries link (their
# DT_NEEDED entries, resolved by ldd), one a line, sorted: what a runtime image installs for
# them; apt adds those packages' own dependencies, which are the rest of the ldd closure.
# Derived where the binaries were built, so the container images never carry a hand-kept
# list that drifts from the link line.
#   bash scripts/runtime_packages.sh build/bin/tcap build/bin/tcap-edge ...
# Fails naming the library when one is not found or belongs to no package.
set -euo pipefail
if [ $# -eq 0 ]; then
  echo "usage: $0 BINARY..." >&2
  exit 2
fi

paths=()  # the resolved path of every directly linked library
for bin in "$@"; do
  [ -x "$bin" ] || { echo "runtime_packages: $bin is not an executable (build it first)" >&2; exit 1; }
  resolved="$(ldd "$bin")"
  for soname in $(readelf -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    path="$(awk -v s="$soname" '$1 == s && $2 == "=>" {print $3}' <<<"$resolved")"
    if [ -z "$path" ] || [ "$path" = "not" ]; then
      echo "runtime_packages: $bin needs $soname, which is not found (install the build dependencies)" >&2
      exit 1
    fi
    paths+=("$path")
  done
done

# dpkg lists a file under /usr/lib or /lib (merged /usr), by its own name or the link's
# target: match every spelling against the package file lists in one pass (dpkg -S per
# library takes minutes).
candidates="$(for p in $(printf '%s\n' "${paths[@]}" | sort -u); do
  r="$(readlink -f "$p")"
  for q in "$p" "$r"; do printf '%s %s\n%s %s\n' "$p" "${q#/usr}" "$p" "/usr${q#/usr}"; done
done)"
awk 'NR == FNR { want[$2] = want[$2] " " $1; libs[$1] = 1; next }
     ($0 in want) { pkg = FILENAME; sub(/.*\//, "", pkg); sub(/\.list$/, "", pkg); sub(/:.*/, "", pkg)
                    n = split(want[$0], ls, " "); for (i = 1; i <= n; ++i) owner[ls[i]] = pkg }
     END { bad = 0
           for (l in libs) if (!(l in owner)) { print "runtime_packages: " l " belongs to no Debian package" > "/dev/stderr"; bad = 1 }
           if (bad) exit 1
           for (l in owner) print owner[l] }' <(echo "$candidates") /var/lib/dpkg/info/*.list | sort -u
