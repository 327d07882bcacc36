#!/bin/sh
# Drags the Material panel's kd field (its green channel) for about 5 s at
# 512 x 512 and reads the editor's --frame-log back: for each edit (a frame
# that submitted a render request while the field was held), how many frames
# until an image of it (or of a newer edit) is on screen, at full resolution
# and at any; the render times of the images shown; the frame intervals.
# Run: xvfb-run -a -s "-screen 0 1280x800x24" bench/editor_drag_latency.sh
set -e
SHADELAB=${SHADELAB:-./build/release/editor/shadelab}
STEPS=${STEPS:-165}  # 2 px every 30 ms (plus xdotool's own time): about 5 s
work=$(mktemp -d)
export XDG_CONFIG_HOME="$work/config"
cat > "$work/preset.json" << 'EOF'
{"shadelab": 1, "name": "Red", "material": {"ka": [0.1, 0.0, 0.0], "kd": [0.8, 0.1, 0.1], "ks": [0.5, 0.5, 0.5], "shininess": 30},
 "scene": {"render": {"width": 512, "height": 512}}}
EOF
# Where kd is, from a scripted run of the same window size.
"$SHADELAB" --preset "$work/preset.json" --size 1280x800 --screenshot "$work/layout.png" --dump-layout "$work/layout.txt" 2> /dev/null
set -- $(awk -F'\t' '$1 == "kd" { split($2, r, " "); print int((r[1] + r[3]) / 2), int((r[2] + r[4]) / 2) }' "$work/layout.txt")
x=$1 y=$2

"$SHADELAB" --preset "$work/preset.json" --size 1280x800 --frame-log "$work/frames.txt" 2> /dev/null &
pid=$!
xdotool search --sync --name Shadelab > /dev/null
sleep 2
xdotool mousemove "$x" "$y" mousedown 1
sleep 0.15
steps=""
i=1; while [ $i -le "$STEPS" ]; do steps="$steps mousemove $((x + 2 * i)) $y sleep 0.03"; i=$((i + 1)); done
xdotool $steps
xdotool mouseup 1
sleep 0.5
kill $pid

echo "load average before the analysis: $(cut -d' ' -f1-3 /proc/loadavg)"
# Columns (editor/frame_log.h): frame time_ms submitted interactive shown coarse width height render_ms
awk '
function pct(a, n, p,   i, j, t) {  # the p-th percentile of a[1..n] (sorts a)
    for (i = 2; i <= n; i++) { t = a[i]; for (j = i - 1; j >= 1 && a[j] > t; j--) a[j + 1] = a[j]; a[j + 1] = t }
    return a[int((n - 1) * p / 100) + 1]
}
/^#/ { next }
{ n++; t[n] = $2; sub_[n] = $3; inter[n] = $4; shown[n] = $5; coarse[n] = $6; w[n] = $7; h[n] = $8; ms[n] = $9 }
END {
    for (k = 2; k <= n; k++) {
        if (sub_[k] == sub_[k - 1] || !inter[k]) continue
        edits++
        full = 0; any = 0
        for (f = k + 1; f <= n && !full; f++) {
            if (shown[f] < sub_[k]) continue
            if (!any) { any = f - k; any_ms[edits] = t[f] - t[k] }
            if (!coarse[f] && w[f] == 512 && h[f] == 512) { full = f - k; full_ms[edits] = t[f] - t[k] }
        }
        fhist[full > 3 ? 3 : full]++; ahist[any > 3 ? 3 : any]++
        if (full) nfull++
    }
    for (k = 2; k <= n; k++) {
        if (shown[k] != shown[k - 1] && inter[k]) {  # a newly shown image during the drag
            if (coarse[k]) { nc++; crender[nc] = ms[k] } else { nf++; frender[nf] = ms[k] }
        }
        if (inter[k] && inter[k - 1]) { ni++; interval[ni] = t[k] - t[k - 1] }
    }
    printf "%d edits in %d frames\n", edits, n
    printf "frames from an edit to its full 512^2 image: 1: %d (%.0f %%)  2: %d  3+: %d  never: %d\n", fhist[1], 100 * fhist[1] / edits, fhist[2], fhist[3], fhist[0]
    printf "frames from an edit to any image of it:      1: %d (%.0f %%)  2: %d  3+: %d  never: %d\n", ahist[1], 100 * ahist[1] / edits, ahist[2], ahist[3], ahist[0]
    if (nfull) printf "ms from the frame of an edit to the frame of its full image: median %.1f, 90th percentile %.1f\n", pct(full_ms, nfull, 50), pct(full_ms, nfull, 90)
    printf "images shown during the drag: %d full, %d coarse\n", nf, nc
    if (nf) printf "render time of the full ones (ms): median %.2f, 90th percentile %.2f, max %.2f\n", pct(frender, nf, 50), pct(frender, nf, 90), pct(frender, nf, 100)
    if (nc) printf "render time of the coarse ones (ms): median %.2f, max %.2f\n", pct(crender, nc, 50), pct(crender, nc, 100)
    if (ni) printf "frame interval during the drag (ms): median %.1f, 90th percentile %.1f\n", pct(interval, ni, 50), pct(interval, ni, 90)
}' "$work/frames.txt"
rm -rf "$work"
