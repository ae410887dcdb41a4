#!/bin/bash
# One posing flow in a real GLFW window with real X input (xdotool), for scripted_flows_test.cc.
# Run under xvfb-run. usage: real_window_flow.sh EDITOR POSE.glb OUTDIR arm|chest
#   arm:   click the right hand (title.click: no '*'), then drag it 120 px left (title.drag: '*')
#   chest: drag the right hand into the chest and hold it there
# The editor saves its pose to OUTDIR/out.glb when its run is over; this waits for that.
set -u
editor=$1 pose=$2 out=$3 flow=$4
# The input takes about 3.5 s: the editor runs at least 8 s, however fast llvmpipe draws (450
# frames were 9 s at 50 fps, and ran out before the input at the 150+ fps of an idle machine).
seconds=8

"$editor" --size 960x640 --seconds "$seconds" --joints-json "$out/joints.json" --save-pose "$out/out.glb" \
  --screenshot "$out/window.png" "$pose" > "$out/editor.log" 2>&1 &
pid=$!
for _ in $(seq 100); do [ -s "$out/joints.json" ] && break; sleep 0.1; done
[ -s "$out/joints.json" ] || { echo "the editor wrote no joints.json"; cat "$out/editor.log"; exit 1; }
window=$(xdotool search --sync --name Untangle | head -1)

# "RightHand": [430.81, 303.83] -> pixel of a joint, rounded
pixel() { sed -n "s/^ *\"$1\": \[\([0-9.-]*\), \([0-9.-]*\)\].*/\1 \2/p" "$out/joints.json" | awk '{printf "%d %d", $1 + 0.5, $2 + 0.5}'; }
read -r hx hy <<< "$(pixel RightHand)"
read -r cx cy <<< "$(pixel Chest)"
xdotool mousemove --window "$window" "$hx" "$hy"
sleep 0.3
if [ "$flow" = arm ]; then
  xdotool click 1
  sleep 0.4
  xdotool getwindowname "$window" > "$out/title.click"
  xdotool mousedown 1
  for i in $(seq 1 30); do xdotool mousemove --window "$window" $((hx - 4 * i)) "$hy"; sleep 0.03; done
else
  xdotool mousedown 1
  for i in $(seq 1 30); do
    xdotool mousemove --window "$window" $((hx + (cx - hx) * i / 30)) $((hy + (cy - hy) * i / 30))
    sleep 0.03
  done
fi
sleep 0.6  # held: a blocked limb keeps pressing toward the cursor
xdotool mouseup 1
sleep 0.4
xdotool getwindowname "$window" > "$out/title.drag"
kill -0 "$pid" 2> /dev/null || { echo "the editor's $seconds seconds ran out before the input was done"; exit 1; }
wait "$pid"
