# Independent reference values for tests/scene (json/struct only, no glTF library):
# python3 engine_stats.py /usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
import json, struct, sys, math
d = open(sys.argv[1], 'rb').read()
jl, jt = struct.unpack_from('<II', d, 12)
j = json.loads(d[20:20+jl])
off = 20 + jl
bl, bt = struct.unpack_from('<II', d, off)
bin_ = d[off+8: off+8+bl]
def mat_mul(a, b):  # column-major 4x4 as list of 16
    r = [0.0]*16
    for c in range(4):
        for rr in range(4):
            r[c*4+rr] = sum(a[k*4+rr]*b[c*4+k] for k in range(4))
    return r
def trs(n):
    if 'matrix' in n: return [float(x) for x in n['matrix']]
    t = n.get('translation', [0,0,0]); q = n.get('rotation', [0,0,0,1]); s = n.get('scale', [1,1,1])
    x,y,z,w = q
    R = [1-2*(y*y+z*z), 2*(x*y+z*w), 2*(x*z-y*w), 0,
         2*(x*y-z*w), 1-2*(x*x+z*z), 2*(y*z+x*w), 0,
         2*(x*z+y*w), 2*(y*z-x*w), 1-2*(x*x+y*y), 0, 0,0,0,1]
    S = [s[0],0,0,0, 0,s[1],0,0, 0,0,s[2],0, 0,0,0,1]
    T = [1,0,0,0, 0,1,0,0, 0,0,1,0, t[0],t[1],t[2],1]
    return mat_mul(T, mat_mul(R, S))
def positions(acc_i):
    a = j['accessors'][acc_i]; bv = j['bufferViews'][a['bufferView']]
    stride = bv.get('byteStride', 12); base = bv.get('byteOffset', 0) + a.get('byteOffset', 0)
    return [struct.unpack_from('<fff', bin_, base + i*stride) for i in range(a['count'])]
def tri_count(p):
    n = j['accessors'][p['indices']]['count'] if 'indices' in p else j['accessors'][p['attributes']['POSITION']]['count']
    return n // 3
unique = sum(tri_count(p) for m in j['meshes'] for p in m['primitives'])
lo = [math.inf]*3; hi = [-math.inf]*3; inst = 0; ninst = 0
def walk(i, parent):
    global inst, ninst
    n = j['nodes'][i]; w = mat_mul(parent, trs(n))
    if 'mesh' in n:
        ninst += 1
        for p in j['meshes'][n['mesh']]['primitives']:
            inst += tri_count(p)
            for (x,y,z) in positions(p['attributes']['POSITION']):
                for k in range(3):
                    v = w[k]*x + w[4+k]*y + w[8+k]*z + w[12+k]
                    lo[k] = min(lo[k], v); hi[k] = max(hi[k], v)
    for c in n.get('children', []): walk(c, w)
I = [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]
for r in j['scenes'][j.get('scene', 0)]['nodes']: walk(r, I)
print('unique', unique, 'instanced', inst, 'instances', ninst, 'meshes', len(j['meshes']))
print('lower', ['%.9g' % v for v in lo]); print('upper', ['%.9g' % v for v in hi])
