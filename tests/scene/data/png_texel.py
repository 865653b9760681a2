# Independent PNG texel reader (8-bit palette/RGB/RGBA, non-interlaced) with zlib/struct only:
# python3 png_texel.py /usr/share/assimp/models/glTF2/BoxTextured-glTF/CesiumLogoFlat.png 0,0 50,150 150,60
import struct, zlib, sys
d = open(sys.argv[1], 'rb').read(); pos = 8; idat = b''; pal = None
while pos < len(d):
    ln, = struct.unpack('>I', d[pos:pos+4]); typ = d[pos+4:pos+8]; body = d[pos+8:pos+8+ln]; pos += 12 + ln
    if typ == b'IHDR': w, h, bd, ct, _, _, il = struct.unpack('>IIBBBBB', body)
    if typ == b'IDAT': idat += body
    if typ == b'PLTE': pal = [body[i:i+3] for i in range(0, len(body), 3)]
bpp = {3: 1, 2: 3, 6: 4, 0: 1}[ct]; raw = zlib.decompress(idat); stride = w * bpp
rows = []; prev = bytearray(stride); p = 0
for y in range(h):
    f = raw[p]; line = bytearray(raw[p+1:p+1+stride]); p += 1 + stride
    for i in range(stride):
        a = line[i-bpp] if i >= bpp else 0; b = prev[i]; c = prev[i-bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2*c)
            pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            line[i] = (line[i] + pr) & 255
    rows.append(line); prev = line
for xy in sys.argv[2:]:
    x, y = map(int, xy.split(','))
    px = rows[y][x*bpp:(x+1)*bpp]
    print(xy, list(pal[px[0]]) if ct == 3 else list(px))
