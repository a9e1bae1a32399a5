#!/usr/bin/env bash
# A signal during a headless recording or screenshot (Ctrl-C, kill, a closed terminal) leaves
# the old file as it was and no temporary beside it (docs/recording.md).
#   signal_test.sh WORKBENCH XVFB_RUN DIR
set -uo pipefail
set -m  # job control: the background runs below take SIGINT as a terminal's foreground would
workbench="$1"
xvfb_run="$2"
dir="$3"
rm -rf "$dir"
mkdir -p "$dir"
failures=0

for sig in TERM INT HUP; do
  for mode in record screenshot; do
    if [ "$mode" = record ]; then
      out="$dir/talk-$sig.mp4"
      args=(--record "$out" --from 0 --to 600 --fps 10 --speed 1)
    else
      out="$dir/shot-$sig.png"
      args=(--screenshot "$out" --at 100000)
    fi
    name="$(basename "$out")"
    printf 'the old file\n' > "$out"
    "$xvfb_run" -a -s "-noreset -screen 0 1600x1000x24" "$workbench" --preset paper-tracking "${args[@]}" \
      2> "$dir/stderr-$sig-$mode" &
    runner=$!
    temporary=""
    for _ in $(seq 1 300); do
      temporary="$(ls -A "$dir" | grep -E "^\.${name//./\\.}\..*\.tmp$" || true)"
      [ -n "$temporary" ] && break
      sleep 0.1
    done
    pid="$(pgrep -n -f -- "${args[0]} $out" || true)"
    if [ -z "$temporary" ] || [ -z "$pid" ]; then
      echo "FAIL: $mode: the workbench did not start writing $out (temporary '$temporary', pid '$pid')"
      cat "$dir/stderr-$sig-$mode"
      kill "$runner" 2> /dev/null
      failures=$((failures + 1))
      continue
    fi
    sleep 0.5  # into the run
    kill "-$sig" "$pid"
    wait "$runner"
    left="$(ls -A "$dir" | grep -E '\.tmp$' || true)"
    if [ -n "$left" ]; then
      echo "FAIL: SIG$sig during --$mode left $left"
      failures=$((failures + 1))
    elif [ "$(cat "$out")" != "the old file" ]; then
      echo "FAIL: SIG$sig during --$mode changed $out"
      failures=$((failures + 1))
    else
      echo "ok: SIG$sig during --$mode: the old file kept, no temporary"
    fi
    rm -f "$dir"/.*.tmp
  done
done
exit $((failures > 0))
