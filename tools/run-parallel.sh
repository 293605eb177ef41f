#!/usr/bin/env bash
# Runs each argument as a shell command, all at once, then prints each command's output in turn and
# fails if any of them failed. The wasm modules' release builds spend most of their time in one
# single-threaded link-time optimisation each, so on two cores three of them side by side take about
# half as long as one after another.
set -u
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
pids=()
for i in $(seq 1 $#); do
  command=${!i}
  bash -c "$command" > "$dir/$i.log" 2>&1 &
  pids+=($!)
done
status=0
for i in $(seq 1 $#); do
  code=0
  wait "${pids[$((i - 1))]}" || code=$?
  echo "\$ ${!i}"
  cat "$dir/$i.log"
  if [ "$code" -ne 0 ]; then echo "run-parallel: exit $code from: ${!i}" >&2; status=1; fi
done
exit $status
