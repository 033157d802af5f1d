import math
class Img:
    def __init__(s, w, h): s.w, s.h = w, h; s.p = bytearray([255] * (w * h * 3))
    def put(s, x, y, c, a=1.0):
        x, y = int(round(x)), int(round(y))
        if 0 <= x < s.w and 0 <= y < s.h:
            i = (y * s.w + x) * 3
            for k in range(3): s.p[i + k] = int(s.p[i + k] * (1 - a) + c[k] * a)
    def line(s, x0, y0, x1, y1, c, a=1.0, width=1):
        n = int(max(abs(x1 - x0), abs(y1 - y0))) + 1
        for i in range(n + 1):
            t = i / n; x = x0 + (x1 - x0) * t; y = y0 + (y1 - y0) * t
            for dx in range(width):
                for dy in range(width): s.put(x + dx - width // 2, y + dy - width // 2, c, a)
    def rect(s, x0, y0, x1, y1, c, fill=True):
        if fill:
            for y in range(int(y0), int(y1) + 1):
                for x in range(int(x0), int(x1) + 1): s.put(x, y, c)
        else:
            s.line(x0, y0, x1, y0, c); s.line(x1, y0, x1, y1, c); s.line(x1, y1, x0, y1, c); s.line(x0, y1, x0, y0, c)
    def circle(s, cx, cy, r, c):
        for i in range(64):
            a, b = 2 * math.pi * i / 64, 2 * math.pi * (i + 1) / 64
            s.line(cx + r * math.cos(a), cy + r * math.sin(a), cx + r * math.cos(b), cy + r * math.sin(b), c)
    def save_ppm(s, path):
        with open(path, 'wb') as f:
            f.write(b'P6 %d %d 255\n' % (s.w, s.h)); f.write(bytes(s.p))
