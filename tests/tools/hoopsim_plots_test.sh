#!/usr/bin/env bash
# `hoopsim trials --plots` end to end: exit status, messages and files, for one case each.
#   hoopsim_plots_test.sh CASE HOOPSIM SCENARIO WORKDIR
# CASE: writes (a fresh nested DIR is created and both PNGs written, each under 300 KB, the
# summary printed), svg (--plot-format svg: both figures as SVG documents, no PNG), bad-format
# (--plot-format pdf: exit non-zero naming the choices, no trial run), bad-trial (--plot-trial
# out of range: exit 2 and the message, before any trial runs), unwritable (a DIR that cannot be created: exit 1 naming it, the summary and JSON still out).
set -u
case_name=${1:?usage: hoopsim_plots_test.sh CASE HOOPSIM SCENARIO WORKDIR}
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
is_png() {  # the 8-byte PNG signature
  [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]
}
max_png_bytes=$((300 * 1024))

rm -rf "$work"
mkdir -p "$work"
case $case_name in
  writes)
    dir=$work/new/plots
    out=$("$hoopsim" trials --scenario "$scenario" --count 3 --jobs 2 --plots "$dir" \
          --plot-trial 2 2>&1)
    rc=$?
    [ $rc -eq 0 ] || fail "exit status $rc, expected 0"
    expect_in "3 trials, seed 1"
    for f in fig9_crossings.png fig10_replans.png; do
      expect_in "wrote $dir/$f"
      is_png "$dir/$f" || fail "$dir/$f is not a PNG file"
      size=$(stat -c %s "$dir/$f" 2>/dev/null || echo 0)
      [ "$size" -lt $max_png_bytes ] || fail "$dir/$f is $size bytes, not under $max_png_bytes"
    done
    ;;
  svg)
    dir=$work/plots
    out=$("$hoopsim" trials --scenario "$scenario" --count 3 --jobs 2 --plots "$dir" \
          --plot-format svg 2>&1)
    rc=$?
    [ $rc -eq 0 ] || fail "exit status $rc, expected 0"
    for f in fig9_crossings fig10_replans; do
      expect_in "wrote $dir/$f.svg"
      head -c 200 "$dir/$f.svg" 2>/dev/null | grep -q "<svg" || fail "$dir/$f.svg is not SVG"
      grep -q "</svg>" "$dir/$f.svg" 2>/dev/null || fail "$dir/$f.svg is not finished"
      [ -e "$dir/$f.png" ] && fail "$dir/$f.png was written too"
    done
    ;;
  bad-format)
    out=$("$hoopsim" trials --scenario "$scenario" --count 3 --plots "$work/plots" \
          --plot-format pdf 2>&1)
    rc=$?
    [ $rc -ne 0 ] || fail "exit status 0 for --plot-format pdf"
    expect_in "--plot-format: pdf not in {png,svg}"
    grep -qF "trials, seed" <<<"$out" && fail "trials ran"
    [ -e "$work/plots" ] && fail "$work/plots was created"
    ;;
  bad-trial)
    out=$("$hoopsim" trials --scenario "$scenario" --count 3 --plots "$work/plots" \
          --plot-trial 3 2>&1)
    rc=$?
    [ $rc -eq 2 ] || fail "exit status $rc, expected 2"
    expect_in "--plot-trial 3 is out of range: the run has 3 trial(s), numbered 0 to 2"
    grep -qF "trials, seed" <<<"$out" && fail "trials ran before the option was checked"
    [ -e "$work/plots" ] && fail "$work/plots was created"
    ;;
  unwritable)
    : >"$work/file"
    out=$("$hoopsim" trials --scenario "$scenario" --count 3 --json "$work/run.json" \
          --plots "$work/file/plots" 2>&1)
    rc=$?
    [ $rc -eq 1 ] || fail "exit status $rc, expected 1"
    expect_in "cannot create directory $work/file/plots"
    expect_in "3 trials, seed 1"
    grep -qF '"count": 3' "$work/run.json" 2>/dev/null || fail "no JSON in $work/run.json"
    ;;
  *)
    fail "unknown case $case_name"
    ;;
esac
[ $status -eq 0 ] && echo "ok: $case_name" || echo "$out"
exit $status
