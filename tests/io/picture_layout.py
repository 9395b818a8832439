"""What a person sees on itplan's pictures, read from the SVG and from its
rendering by librsvg: hand-off markers labelled per task (A1, B1, ...) that
never overlap, labels that overlap nothing and are not cut, and markers that
show (their pixels are the hand-off colour)."""
import subprocess
import xml.etree.ElementTree as ET

from PIL import Image

SVG = "{http://www.w3.org/2000/svg}"
HANDOFF = (0xFF, 0xB0, 0x00)


def groups(root, cls):
    return [g for g in root.iter(SVG + "g") if g.get("class") == cls]


def text_box(t):
    """About where a <text> lies: DejaVu Sans is about 0.6 em wide a character."""
    size = float(t.get("font-size"))
    width = len(t.text or "") * size * (0.66 if t.get("font-weight") == "bold" else 0.6)
    x, y = float(t.get("x")), float(t.get("y"))
    x0 = {"start": x, "middle": x - width / 2, "end": x - width}[t.get("text-anchor", "start")]
    return (x0, y - 0.8 * size, x0 + width, y + 0.2 * size)


def overlap(a, b):
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return w > 0.5 and h > 0.5


def render(rsvg, svg):
    png = svg + ".rsvg.png"
    run = subprocess.run([rsvg, svg, "-o", png], capture_output=True, text=True)
    assert run.returncode == 0, f"rsvg-convert failed on {svg}: {run.stderr}"
    return Image.open(png).convert("RGB")


def near(pixel, colour, tolerance=40):
    return all(abs(p - c) <= tolerance for p, c in zip(pixel, colour))


def check_map(rsvg, svg, ntasks):
    """Problems of a map picture, as sentences (empty when it reads well)."""
    root = ET.parse(svg).getroot()
    width, height = float(root.get("width")), float(root.get("height"))
    problems = []
    markers = []
    for g in groups(root, "handoff"):
        label = g.find(SVG + "text").text
        circle = max(g.findall(SVG + "circle"), key=lambda c: float(c.get("r")))
        markers.append((label, float(circle.get("cx")), float(circle.get("cy")), float(circle.get("r"))))
    labels = [m[0] for m in markers]
    if len(set(labels)) != len(labels):
        problems.append(f"hand-off labels repeat: {labels}")
    for label in labels:
        if not (label[:-1].isalpha() and label[-1].isdigit() and ord(label[0]) - ord("A") < ntasks):
            problems.append(f"hand-off label {label!r} is not a task letter and a number")
    for i, a in enumerate(markers):
        for b in markers[:i]:
            if (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2 < (a[3] + b[3]) ** 2:
                problems.append(f"hand-off markers {a[0]} and {b[0]} overlap")
    boxes = []
    for cls in ("robot", "task", "placement"):
        for g in groups(root, cls):
            for t in g.iter(SVG + "text"):
                box = text_box(t)
                if box[0] < 0 or box[2] > width or box[1] < 0 or box[3] > height:
                    problems.append(f"label {t.text!r} is cut by the picture's edge")
                for other_text, other in boxes:
                    if overlap(box, other):
                        problems.append(f"labels {t.text!r} and {other_text!r} overlap")
                for m in markers:
                    if overlap(box, (m[1] - m[3], m[2] - m[3], m[1] + m[3], m[2] + m[3])):
                        problems.append(f"label {t.text!r} covers hand-off marker {m[0]}")
                boxes.append((t.text, box))
    image = render(rsvg, svg)
    scale = image.width / width
    for label, cx, cy, r in markers:
        # Above the label's text, inside the ring: the hand-off colour shows.
        pixel = image.getpixel((int(cx * scale), int((cy - 0.6 * r) * scale)))
        if not near(pixel, HANDOFF):
            problems.append(f"hand-off marker {label} does not show: pixel {pixel}")
    return problems


def check_timeline(rsvg, svg, plan):
    """Each hand-off drawn on the giver's row and the receiver's only."""
    root = ET.parse(svg).getroot()
    problems = []
    robots = [r["robot"] for r in plan["schedule"]["robots"]]
    rows = {}
    for g in groups(root, "robot-row"):
        rows[g.find(SVG + "title").text] = float(g.find(SVG + "text").get("y"))
    image = render(rsvg, svg)
    scale = image.width / float(root.get("width"))
    events = [e for e in plan["schedule"]["events"] if e["event"] == "handoff"]
    for g, e in zip(groups(root, "handoff"), events):
        bars = g.findall(SVG + "path")
        if len(bars) != 2:
            problems.append(f"hand-off {g.find(SVG + 'title').text}: {len(bars)} bars, expected 2")
            continue
        xs = [float(v.split(",")[0]) for v in bars[0].get("d").strip("MZ").split("L")]
        x = int((min(xs) + 1) * scale)
        between = [r for r in robots if r not in (e["robot"], e["to"]) and
                   min(rows[e["robot"]], rows[e["to"]]) < rows[r] < max(rows[e["robot"]], rows[e["to"]])]
        def busy(r):
            # A robot between may hand over at that time itself (its own bar is right there).
            return any(r in (o["robot"], o["to"]) and o["time"] < e["time"] + e["duration"] and
                       e["time"] < o["time"] + o["duration"] for o in events)
        for r in (r for r in between if not busy(r)):
            pixel = image.getpixel((x, int((rows[r] - 5) * scale)))
            if near(pixel, HANDOFF, 20):
                problems.append(f"hand-off {e['robot']} to {e['to']} drawn on {r}'s row, which takes no part")
        for r in (e["robot"], e["to"]):
            pixel = image.getpixel((x + 1, int((rows[r] - 5) * scale)))
            if not near(pixel, HANDOFF):
                problems.append(f"hand-off {e['robot']} to {e['to']} not on {r}'s row: pixel {pixel}")
    problems += check_handoff_labels(root, image, scale, len(events))
    if not groups(root, "legend"):
        problems.append("the timeline has no legend")
    return problems


def check_handoff_labels(root, image, scale, handoffs):
    """Each hand-off labelled on both its bars; no label cut by the picture's
    edge or by another label, and each on its hand-off-coloured tab."""
    problems = []
    width = float(root.get("width"))
    labels = groups(root, "handoff-label")
    if len(labels) != 2 * handoffs:
        problems.append(f"{len(labels)} hand-off labels, expected 2 for each of {handoffs} hand-offs")
    boxes = []
    for g in labels:
        t = g.find(SVG + "text")
        box = text_box(t)
        if box[0] < 0 or box[2] > width:
            problems.append(f"hand-off label {t.text!r} is cut by the picture's edge")
        for other_text, other in boxes:
            if overlap(box, other):
                problems.append(f"hand-off labels {t.text!r} and {other_text!r} overlap")
        boxes.append((t.text, box))
        # Just above the text's top, inside the tab: the hand-off colour.
        pixel = image.getpixel((int(0.5 * (box[0] + box[2]) * scale), int((box[1] - 1) * scale)))
        if not near(pixel, HANDOFF):
            problems.append(f"hand-off label {t.text!r} is not on its tab: pixel {pixel}")
    return problems
