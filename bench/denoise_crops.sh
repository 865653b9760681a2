#!/usr/bin/env bash
# The before/after picture of docs/denoise.md and the README from the frames
# bench/denoise_measure.sh wrote: a 3 x 2 grid of the same crop (raw 16 spp,
# à-trous, NFOR, temporal 4 + NFOR, 128 spp, the reference), tone mapped like
# camanim's PNGs would be (sRGB), each labelled.
#   [REF=dir REF_LABEL=text LABEL_COLOR=r,g,b] bench/denoise_crops.sh OUT_DIR FRAME CROP OUTPUT.png   (CROP as WxH+X+Y)
set -euo pipefail
out="$1" frame="$(printf %04d "$2")" crop="$3" picture="$4"
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
args=()
tile() {  # tile DIR LABEL: appends a labelled crop to the oiiotool arguments
  args+=("$out/$1/frame_$frame.exr" --ch R,G,B --crop "$crop" --origin +0+0 --fullpixels --resize 200%
         --colorconvert linear sRGB --text:x=6:y=18:size=14:color=${LABEL_COLOR:-1,1,1}:font=$font "$2")
}
tile s16 "16 spp"
tile atrous "16 spp + a-trous"
tile nfor "16 spp + NFOR"
tile nfor_t4 "temporal 4 + NFOR"
tile s128 "128 spp"
tile "${REF:-ref}" "${REF_LABEL:-reference}"
oiiotool "${args[@]}" --mosaic:pad=4 3x2 -d uint8 -o "$picture"
