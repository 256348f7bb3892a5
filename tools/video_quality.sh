#!/usr/bin/env bash
# How close a video is to a reference of the same frames: size, bit rate, SSIM and PSNR (FFmpeg's
# ssim and psnr filters). Make the reference lossless from the same trial, e.g.
#   autoscan run worlds/valley.yaml --budget-s 60 --video ref.mp4 --fps 5 --video-crf 0
#   autoscan run worlds/valley.yaml --budget-s 60 --video test.mp4 --fps 5
#   bash tools/video_quality.sh ref.mp4 test.mp4
# Needs the ffmpeg program (Debian: apt-get install ffmpeg); the project itself does not.
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: bash tools/video_quality.sh REFERENCE.mp4 VIDEO.mp4 [VIDEO.mp4 ...]" >&2
  exit 2
fi
command -v ffmpeg >/dev/null || { echo "video_quality.sh: no ffmpeg; apt-get install ffmpeg" >&2; exit 2; }
ref="$1"
shift
for f in "$ref" "$@"; do
  [[ -f "$f" ]] || { echo "video_quality.sh: $f: no such file" >&2; exit 2; }
done
seconds=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$ref")
printf '%-40s %10s %10s %8s %8s %8s\n' video MB Mbit/s SSIM PSNR_dB min_dB
for f in "$ref" "$@"; do
  bytes=$(stat -c %s "$f")
  scores=$(ffmpeg -hide_banner -nostats -i "$f" -i "$ref" \
    -lavfi '[0:v][1:v]ssim;[0:v][1:v]psnr' -f null - 2>&1 | grep -E 'SSIM|PSNR')
  ssim=$(grep -oE 'All:[0-9.]+' <<<"$scores" | head -1 | cut -d: -f2)
  psnr=$(grep -oE 'average:[0-9.inf]+' <<<"$scores" | cut -d: -f2)
  low=$(grep -oE 'min:[0-9.inf]+' <<<"$scores" | cut -d: -f2)
  awk -v f="$f" -v b="$bytes" -v s="$seconds" -v q="$ssim" -v p="$psnr" -v m="$low" \
    'BEGIN { printf "%-40s %10.1f %10.2f %8s %8s %8s\n", f, b / 1e6, 8 * b / s / 1e6, q, p, m }'
done
