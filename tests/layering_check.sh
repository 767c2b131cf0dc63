#!/usr/bin/env bash
# The layout is the architecture: each layer includes only from the layers below it
# (core < io, config < daemon < tools). Fails naming every include that points up or across.
set -u
top=${1:?usage: layering_check.sh SOURCE_DIR}
cd "$top" || exit 2
status=0
check() {
  local layer=$1 forbidden=$2 hits
  hits=$(grep -rnE "#include \"($forbidden)/" "$layer" --include='*.hpp' --include='*.cpp' --include='*.in' || true)
  if [ -n "$hits" ]; then
    echo "$layer/ must not include from $forbidden/:"
    echo "$hits"
    status=1
  fi
}
check core 'io|config|daemon|tools'
check io 'config|daemon|tools'
check config 'io|daemon|tools'
check daemon 'tools'
# daemon/'s own libraries (rt, control, service) sit below the daemon shell: they include
# each other's headers at most, never the shell's (no include cycle within daemon/).
for module in rt control service; do
  hits=$(grep -rnE '#include "daemon/' "daemon/$module" --include='*.hpp' --include='*.cpp' |
    grep -vE '#include "daemon/(rt|control|service)/' || true)
  if [ -n "$hits" ]; then
    echo "daemon/$module/ must not include from daemon/ outside rt, control and service:"
    echo "$hits"
    status=1
  fi
done
# Within core/ and within io/, the modules (core/control, core/flight, io/dds, io/wire, ...;
# the files at the layer's top are its module "top") form no include cycle: the graph of which
# module includes which is acyclic (a module may include itself).
acyclic() {
  local layer=$1 cycle
  cycle=$(grep -rHoE "^[[:space:]]*#[[:space:]]*include \"$layer/[^\"]+" "$layer" \
    --include='*.hpp' --include='*.cpp' |
    awk -F: -v layer="$layer" '
      function module(path,   rest) {
        rest = substr(path, length(layer) + 2)
        return index(rest, "/") ? substr(rest, 1, index(rest, "/") - 1) : "top"
      }
      { to = $2; sub(/^.*include "/, "", to); a = module($1); b = module(to); if (a != b) print a, b }' |
    sort -u | tsort 2>&1 >/dev/null | grep -iE "loop|cycle" -A20 || true)
  if [ -n "$cycle" ]; then
    echo "$layer/'s modules include each other in a cycle:"
    echo "$cycle"
    status=1
  fi
}
acyclic core
acyclic io
[ $status -eq 0 ] &&
  echo "layering ok: core < io, config < daemon < tools; daemon/{rt,control,service} < daemon/;" \
    "core's and io's modules acyclic"
exit $status
