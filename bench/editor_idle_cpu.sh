#!/bin/sh
# Measures the editor's CPU use while idle (nothing changes: it must sleep in
# glfwWaitEvents) and while the mouse moves over the preview (the inspector
# probes every pixel it crosses). Run: xvfb-run -a -s "-screen 0 1280x800x24" bench/editor_idle_cpu.sh
set -e
SHADELAB=${SHADELAB:-./build/release/editor/shadelab}
export XDG_CONFIG_HOME=$(mktemp -d)
"$SHADELAB" --preset presets/materials/gold.json --size 1280x800 2>/dev/null &
pid=$!
xdotool search --sync --name Shadelab > /dev/null
sleep 3  # first renders done
ticks() { awk '{print $14 + $15}' /proc/$pid/stat; }
hz=$(getconf CLK_TCK)
t0=$(ticks); sleep 10; t1=$(ticks)
echo "idle: $(( (t1 - t0) * 1000 / hz )) ms of CPU in 10 s"
t0=$(ticks)
i=0; while [ $i -lt 100 ]; do xdotool mousemove $((500 + i * 3)) 400; sleep 0.05; i=$((i + 1)); done
t1=$(ticks)
echo "hovering the preview (100 moves in ~5 s): $(( (t1 - t0) * 1000 / hz )) ms of CPU"
kill $pid
rm -rf "$XDG_CONFIG_HOME"
