#!/usr/bin/env bash
# `hoopsim trials --sweep` end to end, one case each:
#   hoopsim_sweep_test.sh CASE HOOPSIM SCENARIO WORKDIR
# CASE: runs (3 values x 4 trials: the table with a row per value and sweep.png written, under
# 300 KB),
# bad-spec (a malformed spec: exit 2 quoting it, no trial run), bad-value (a value outside the
# key's range: exit 2 with the loader's message, before any trial runs).
set -u
case_name=${1:?usage: hoopsim_sweep_test.sh CASE HOOPSIM SCENARIO WORKDIR}
hoopsim=${2:?} scenario=${3:?} work=${4:?}
status=0
out=""
fail() {
  echo "FAIL: $*"
  status=1
}
expect_in() {  # expect_in PATTERN: the output contains the fixed string PATTERN
  grep -qF -- "$1" <<<"$out" || fail "output lacks '$1'"
}

rm -rf "$work"
mkdir -p "$work"
case $case_name in
  runs)
    out=$("$hoopsim" trials --scenario "$scenario" --count 4 --jobs 2 \
          --sweep mocap.position_noise=0:0.003:3 --plots "$work/plots" 2>&1)
    rc=$?
    [ $rc -eq 0 ] || fail "exit status $rc, expected 0"
    expect_in "sweep of mocap.position_noise over scenario paper: 3 values"
    for v in 0 0.0015 0.003; do
      grep -qE "^ +$v +[0-9.]+ +([0-9.]+|-) +[0-4] +4$" <<<"$out" || fail "no row for $v"
    done
    expect_in "wrote $work/plots/sweep.png"
    [ "$(head -c 8 "$work/plots/sweep.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] ||
      fail "sweep.png is not a PNG file"
    [ "$(stat -c %s "$work/plots/sweep.png")" -lt $((300 * 1024)) ] ||
      fail "sweep.png is 300 KB or more"
    ;;
  bad-spec)
    out=$("$hoopsim" trials --scenario "$scenario" --count 4 --sweep radio.loss_probability=0:0.1 2>&1)
    rc=$?
    [ $rc -eq 2 ] || fail "exit status $rc, expected 2"
    expect_in "--sweep 'radio.loss_probability=0:0.1': expected FROM:TO:STEPS after '=', found '0:0.1'"
    grep -qF "sweep of" <<<"$out" && fail "trials ran"
    ;;
  bad-value)
    out=$("$hoopsim" trials --scenario "$scenario" --count 4 --sweep radio.loss_probability=0.5:1.5:3 2>&1)
    rc=$?
    [ $rc -eq 2 ] || fail "exit status $rc, expected 2"
    expect_in "with radio.loss_probability=1.5:"
    expect_in "radio.loss_probability: expected a number in [0, 1], found 1.5"
    grep -qF "sweep of" <<<"$out" && fail "trials ran"
    ;;
  *)
    fail "unknown case $case_name"
    ;;
esac
[ $status -eq 0 ] && echo "ok: $case_name" || echo "$out"
exit $status
