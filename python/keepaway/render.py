"""Pictures of keepaway frames as RGB arrays (numpy only): the region, the players with their numbers' colours and
body directions, the ball."""
import numpy as np

KEEPER = (40, 90, 230)
TAKER = (220, 40, 40)
BALL = (255, 255, 255)
GRASS = (30, 120, 40)
LINE = (235, 235, 235)


def _disk(img, cx, cy, r, colour):
    h, w, _ = img.shape
    y0, y1 = max(0, int(cy - r) - 1), min(h, int(cy + r) + 2)
    x0, x1 = max(0, int(cx - r) - 1), min(w, int(cx + r) + 2)
    if y0 >= y1 or x0 >= x1:
        return
    yy, xx = np.mgrid[y0:y1, x0:x1]
    img[y0:y1, x0:x1][(xx - cx) ** 2 + (yy - cy) ** 2 <= r * r] = colour


def _segment(img, x0, y0, x1, y1, colour):
    n = int(max(abs(x1 - x0), abs(y1 - y0))) + 1
    xs = np.clip(np.rint(np.linspace(x0, x1, n)).astype(int), 0, img.shape[1] - 1)
    ys = np.clip(np.rint(np.linspace(y0, y1, n)).astype(int), 0, img.shape[0] - 1)
    img[ys, xs] = colour


def draw_frame(frame, size=400, margin_m=2.0):
    """An HxWx3 uint8 picture of `frame` (Env.frame(): ball, region, players rows keeper/unum/x/y/body), the region
    filling `size` pixels across plus `margin_m` metres around it. The field's y axis points down, as rcssserver's."""
    length, width = frame["region"]
    span_x, span_y = length + 2 * margin_m, width + 2 * margin_m
    scale = size / max(span_x, span_y)
    w, h = int(round(span_x * scale)), int(round(span_y * scale))
    img = np.empty((h, w, 3), dtype=np.uint8)
    img[:] = GRASS

    def px(x, y):
        return (x + span_x / 2) * scale, (y + span_y / 2) * scale

    corners = [px(-length / 2, -width / 2), px(length / 2, -width / 2), px(length / 2, width / 2),
               px(-length / 2, width / 2)]
    for (ax, ay), (bx, by) in zip(corners, corners[1:] + corners[:1]):
        _segment(img, ax, ay, bx, by, LINE)
    r = max(2.0, 0.6 * scale)
    for keeper, unum, x, y, body in frame["players"]:
        cx, cy = px(x, y)
        colour = KEEPER if keeper else TAKER
        _disk(img, cx, cy, r, colour)
        a = np.radians(body)
        _segment(img, cx, cy, cx + 2 * r * np.cos(a), cy + 2 * r * np.sin(a), colour)
    bx, by = px(*frame["ball"])
    _disk(img, bx, by, max(1.5, 0.35 * scale), BALL)
    return img
