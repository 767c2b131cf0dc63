#!/usr/bin/env bash
# layering_check.sh on small made-up trees: an include that points up, and a cycle between
# modules of core/ and of io/, each fail naming what is wrong; the same trees mended pass.
set -u
check=$(realpath "${1:?usage: layering_check_test.sh LAYERING_CHECK}")
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
mkdir -p "$tree"/{core/a,core/b,io/x,config,daemon/rt,daemon/control,daemon/service}
cd "$tree" || exit 2
echo '#include "core/b/b.hpp"' >core/a/a.hpp
echo '  #include "core/a/a.hpp"' >core/b/b.hpp # indented: still an include
echo '#include "io/x/x.hpp"' >io/top.hpp
echo '#include "io/top.hpp"' >io/x/x.hpp
echo '#include "daemon/flight_runtime.hpp"' >config/c.hpp
echo '#include "daemon/session.hpp"' >daemon/rt/r.hpp
out=$("$check" "$tree") && fail "a tree with cycles and upward includes passed: $out"
grep -q "core/'s modules include each other in a cycle" <<<"$out" || fail "no core cycle in: $out"
grep -q "io/'s modules include each other in a cycle" <<<"$out" || fail "no io cycle in: $out"
grep -q "config/ must not include from io|daemon|tools/" <<<"$out" || fail "no upward include: $out"
grep -q "daemon/rt/ must not include from daemon/ outside" <<<"$out" || fail "no rt rule in: $out"
# Mended: each cycle broken on one side, the other direction kept (an edge is no cycle).
: >core/b/b.hpp
: >io/x/x.hpp
: >config/c.hpp
echo '#include "daemon/control/c.hpp"' >daemon/rt/r.hpp
out=$("$check" "$tree") || fail "the mended tree failed: $out"
echo "ok: cycles in core/ and io/, an upward include and daemon/rt's rule are each found;" \
  "the mended tree, with one include left between modules, passes"
