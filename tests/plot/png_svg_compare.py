#!/usr/bin/env python3
"""Every figure looks the same in PNG and SVG.

   python3 png_svg_compare.py WORK_DIR FIGURE_DIR...

Each PNG with an SVG of the same name beside it is compared with that SVG as a browser draws
it: headless Chromium renders the SVGs (all on one page, each scaled to its PNG's pixel size),
and the two pictures are compared ink for ink. A mark is "missing" from one picture when the
other has ink there and it has none within a few pixels: that tolerance absorbs the two
renderers' different fonts and anti-aliasing, and still catches a ring drawn white, a curve
or label not drawn, a marker of another size, or a legend in another place. The ink is compared
colour class by colour class (dark, grey, coloured), so that a grey ring drawn white stands out
from the text the two renderers set a few pixels apart: with the path plot's rings stroked white
(the defect this test was written for) 29 % of its grey ink is missing, against at most 12 % for
any figure as drawn today. Fails when more than MAX_MISSING of one class's ink of either picture
is missing from the other, and says which figure; also fails on any element stroked white.
Exit 77 (CTest: skipped) when Chromium or Pillow is not installed.
"""
import html
import os
import xml.etree.ElementTree as ET
import shutil
import subprocess
import sys

try:
    from PIL import Image, ImageChops, ImageFilter
except ImportError:
    print("SKIPPED: Pillow (Debian package python3-pil) is not installed")
    sys.exit(77)

INK = 225          # a pixel darker than this (grey level, 0-255) is ink: the grid's #e6e6e6 is not
CELL = 4           # [px] the ink is compared on cells of CELL x CELL pixels (a cell is ink if any pixel is)
REACH = 8          # [cells] how far a mark may move between the two renderings (their margins differ)
MAX_MISSING = 0.15  # the largest fraction of one picture's ink of one colour the other may lack
MIN_CELLS = 150    # a colour with fewer ink cells is not judged
PAGE_LIMIT = 12000  # [px] the height of one browser page (Chromium's screenshot limit is 16384)


def flatten(img):
    """The image on white, in RGB."""
    rgba = img.convert("RGBA")
    white = Image.new("RGBA", rgba.size, (255, 255, 255, 255))
    return Image.alpha_composite(white, rgba).convert("RGB")


def cells(mask):
    """A CELL x CELL-pixel cell is ink (255) if any of its pixels is."""
    small = mask.resize((max(1, mask.width // CELL), max(1, mask.height // CELL)), Image.BOX)
    return small.point(lambda v: 255 if v > 0 else 0)


def inks(img):
    """The ink cells of each colour class: dark (text, axes, stable branches), grey (unstable
    branches, rings, leaders) and coloured (curves, markers). Compared class by class, a grey ring
    drawn white is missed among the grey ink however much text the two renderers place apart."""
    rgb = flatten(img)
    r, g, b = rgb.split()
    hi = ImageChops.lighter(ImageChops.lighter(r, g), b)
    lo = ImageChops.darker(ImageChops.darker(r, g), b)
    spread = ImageChops.subtract(hi, lo)
    grey = rgb.convert("L")
    is_ink = grey.point(lambda v: 255 if v < INK else 0)
    coloured = ImageChops.multiply(is_ink, spread.point(lambda v: 255 if v > 25 else 0))
    neutral = ImageChops.subtract(is_ink, coloured)
    dark = ImageChops.multiply(neutral, grey.point(lambda v: 255 if v < 110 else 0))
    light = ImageChops.subtract(neutral, dark)
    return {"dark": cells(dark), "grey": cells(light), "coloured": cells(coloured)}


def missing(a, b):
    """The fraction of a's ink cells with no ink of b within REACH cells."""
    near_b = b.filter(ImageFilter.MaxFilter(2 * REACH + 1))
    lost = ImageChops.subtract(a, near_b)
    total = sum(1 for v in a.getdata() if v)
    return (sum(1 for v in lost.getdata() if v) / total) if total else 0.0, lost


DRAWN = {"path", "polyline", "polygon", "line", "circle", "ellipse", "rect"}
WHITE = {"white", "#fff", "#ffffff", "rgb(255,255,255)"}


def white_strokes(svg):
    """The drawn elements whose stroke is white with no fill: invisible on the white page (gnuplot's
    SVG terminal strokes an 'fs empty' object in its fill colour, white unless one is given)."""
    found = []

    def walk(node, stroke, color):
        attrs = node.attrib
        color = attrs.get("color", color)
        stroke = attrs.get("stroke", stroke)
        style = attrs.get("style", "")
        for part in style.split(";"):
            if part.strip().startswith("stroke:"):
                stroke = part.split(":", 1)[1].strip()
        tag = node.tag.rsplit("}", 1)[-1]
        if tag in DRAWN:
            s = color if stroke == "currentColor" else stroke
            fill = attrs.get("fill", "")
            if s and s.replace(" ", "").lower() in WHITE and fill in ("", "none"):
                found.append(f"<{tag} {' '.join(f'{k}={v!r}' for k, v in list(attrs.items())[:2])}...>")
        for child in node:
            walk(child, stroke, color)

    walk(ET.parse(svg).getroot(), None, None)
    return found


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIPPED: Chromium is not installed (Debian package 'chromium')")
        return 77
    work = os.path.abspath(sys.argv[1])
    os.makedirs(work, exist_ok=True)
    pairs = []
    for d in map(os.path.abspath, sys.argv[2:]):
        for root, _, files in os.walk(d):
            for f in sorted(files):
                if f.endswith(".png") and f[:-4] + ".svg" in files:
                    pairs.append((os.path.join(root, f), os.path.join(root, f[:-4] + ".svg")))
    if not pairs:
        print("FAIL: no PNG and SVG pairs found")
        return 1
    failures = 0
    for _, svg in pairs:
        white = white_strokes(svg)
        if white:
            failures += 1
            print(f"DIFFERENT {svg}: {len(white)} element(s) stroked white on the white page, e.g. {white[0]}")
    # Pages of stacked figures, one browser run per page.
    pages, page, height = [], [], 0
    for png, svg in pairs:
        w, h = Image.open(png).size
        if page and height + h > PAGE_LIMIT:
            pages.append(page)
            page, height = [], 0
        page.append((png, svg, w, h, height))
        height += h
    pages.append(page)
    for k, page in enumerate(pages):
        width = max(p[2] for p in page)
        height = sum(p[3] for p in page)
        doc = os.path.join(work, f"page{k}.html")
        with open(doc, "w") as f:
            f.write('<html><body style="margin:0;background:#fff">')
            for png, svg, w, h, _ in page:
                f.write(f'<img src="file://{html.escape(os.path.abspath(svg))}" '
                        f'style="display:block;width:{w}px;height:{h}px">')
            f.write("</body></html>")
        shot = os.path.join(work, f"page{k}.png")
        subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                        "--no-first-run", "--disable-background-networking", "--disable-component-update",
                        "--disable-sync", f"--user-data-dir={work}/profile", f"--window-size={width},{height}",
                        f"--screenshot={shot}", "file://" + doc],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=180)
        rendered = Image.open(shot)
        for png, svg, w, h, top in page:
            from_svg = inks(rendered.crop((0, top, w, top + h)))
            from_png = inks(Image.open(png))
            name = os.path.relpath(png, os.path.commonpath([p[0] for p in pairs]) or ".")
            worst, report = 0.0, []
            for cls in from_png:
                for a, b, what in ((from_png, from_svg, "PNG"), (from_svg, from_png, "SVG")):
                    lost, where = missing(a[cls], b[cls])
                    report.append(f"{cls} {what} {100 * lost:.1f}")
                    if sum(1 for v in a[cls].getdata() if v) < MIN_CELLS:
                        continue  # too little of this colour for a fraction to mean anything
                    if lost > worst:
                        worst = lost
                    if lost > MAX_MISSING:
                        stem = os.path.join(work, name.replace(os.sep, "_")[:-4])
                        where.save(f"{stem}-{cls}-missing-from-{'svg' if what == 'PNG' else 'png'}.png")
            verdict = "ok" if worst <= MAX_MISSING else "DIFFERENT"
            print(f"{verdict:9s} {name}: worst {100 * worst:.1f} % of a colour's ink missing from the other "
                  f"picture ({', '.join(report)} %)")
            if verdict != "ok":
                failures += 1
    print(f"{len(pairs)} figures compared, {failures} different")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
