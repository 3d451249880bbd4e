# SPDX-License-Identifier: BSD-3-Clause
# Subsamples a doorgeom-synth demonstration sequence (PFM depth) to 320x240 16-bit PNG (mm).
import json, struct, sys, zlib, os
import numpy as np
src, first, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
os.makedirs(out, exist_ok=True)
def read_pfm(p):
    with open(p, 'rb') as f:
        assert f.readline().strip() == b'Pf'
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        d = np.frombuffer(f.read(), dtype='<f4' if scale < 0 else '>f4').reshape(h, w)
    return d[::-1]
def write_png16(p, a):
    h, w = a.shape
    raw = b''.join(b'\x00' + a[y].astype('>u2').tobytes() for y in range(h))
    def chunk(t, d):
        c = struct.pack('>I', len(d)) + t + d
        return c + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 16, 0, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    open(p, 'wb').write(png)
for k in range(16):
    d = read_pfm('%s/%06d_depth.pfm' % (src, first + k))[::2, ::2]
    mm = np.where(np.isfinite(d) & (d > 0), np.round(d * 1000), 0).clip(0, 65535).astype(np.uint16)
    write_png16('%s/%06d_depth.png' % (out, k), mm)
t = json.load(open('%s/%06d_truth.json' % (src, first)))
c = t['depth_camera']
cam = {'width': c['width'] // 2, 'height': c['height'] // 2, 'fx': c['fx'] / 2, 'fy': c['fy'] / 2,
       'cx': c['cx'] / 2, 'cy': c['cy'] / 2}
json.dump(cam, open(out + '/camera.json', 'w'), indent=1)
