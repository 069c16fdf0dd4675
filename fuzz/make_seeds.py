#!/usr/bin/env python3
"""Writes the seed corpora of fuzz/corpus/ (run once; the output is checked in).

Seeds are small valid inputs of every reader, made from our files (configs/,
models/, tests/) and from the public maps in ../shared/data/ (cropped so the
fuzzer works on small inputs), plus a few hand-made variants. Usage:
  fuzz/make_seeds.py RESULTS_DB   (RESULTS_DB: a small `scout experiment run` database)
"""
import json
import pathlib
import shutil
import sqlite3
import struct
import sys
import zlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
DATA = ROOT.parent / "shared" / "data"
OUT = ROOT / "fuzz" / "corpus"


def put(target, name, data):
    d = OUT / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def read_pgm(path):
    raw = path.read_bytes()
    fields, pos = [], 2
    while len(fields) < 3:
        while raw[pos:pos + 1].isspace():
            pos += 1
        if raw[pos:pos + 1] == b"#":
            pos = raw.index(b"\n", pos)
            continue
        start = pos
        while not raw[pos:pos + 1].isspace():
            pos += 1
        fields.append(int(raw[start:pos]))
    w, h, _ = fields
    return w, h, raw[pos + 1:pos + 1 + w * h]


def crop(w, pixels, x0, y0, cw, ch):
    return b"".join(pixels[(y0 + y) * w + x0:(y0 + y) * w + x0 + cw] for y in range(ch))


def png(width, height, colour_type, bit_depth, rows, palette=None):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    body = b"".join(b"\0" + r for r in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr)
    if palette:
        out += chunk(b"PLTE", palette)
    return out + chunk(b"IDAT", zlib.compress(body)) + chunk(b"IEND", b"")


def npy(descr, shape, data, fortran=False):
    dims = f"({shape[0]},)" if len(shape) == 1 else "(" + ", ".join(str(s) for s in shape) + ")"
    header = "{'descr': '%s', 'fortran_order': %s, 'shape': %s, }" % (
        descr, "True" if fortran else "False", dims)
    pad = 64 - (10 + len(header) + 1) % 64
    header += " " * pad + "\n"
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + data


def main():
    if OUT.exists():
        shutil.rmtree(OUT)

    # PGM: crops of two public ROS maps (P5), an ASCII P2, a 16-bit P5, a comment.
    for name in ("depot.pgm", "tb3_sandbox.pgm"):
        w, h, pixels = read_pgm(DATA / "rosmaps" / name)
        c = crop(w, pixels, w // 3, h // 3, 24, 16)
        put("pgm", name, b"P5\n24 16\n255\n" + c)
    put("pgm", "ascii.pgm", "P2\n# a comment\n4 3\n15\n0 15 15 0\n15 7 7 15\n0 0 15 15\n")
    put("pgm", "wide.pgm", b"P5 3 2 65535 " + struct.pack(">6H", 0, 65535, 300, 40000, 1, 2))

    # PNG: a crop of a public ROS map (the whole maps decode too slowly under
    # ASan for a 2 s limit on a loaded machine), and each colour type.
    w, h, pixels = read_pgm(DATA / "rosmaps" / "depot.pgm")
    c = crop(w, pixels, w // 3, h // 3, 32, 24)
    put("png", "depot_crop.png", png(32, 24, 0, 8, [c[y * 32:(y + 1) * 32] for y in range(24)]))
    put("png", "grey8.png", png(4, 3, 0, 8, [bytes([0, 254, 205, 128])] * 3))
    put("png", "grey1.png", png(9, 2, 0, 1, [b"\xa5\x80", b"\x5a\x00"]))
    put("png", "grey16.png", png(2, 2, 0, 16, [b"\x00\x00\xff\xff", b"\x80\x00\x00\x10"]))
    put("png", "rgb.png", png(2, 2, 2, 8, [b"\x00\x00\x00\xff\xff\xff"] * 2))
    put("png", "rgba.png", png(2, 1, 6, 8, [b"\x10\x20\x30\x40\xff\xff\xff\x00"]))
    put("png", "grey_alpha.png", png(2, 1, 4, 8, [b"\x10\xff\xf0\x00"]))
    put("png", "palette.png", png(3, 1, 3, 8, [b"\x00\x01\x02"], palette=b"\x00\x00\x00\xff\xff\xff\x80\x80\x80"))

    # ROS YAML: the public maps' YAML pointing at the fixture images, and the modes.
    for name in ("depot.yaml", "tb3_sandbox.yaml", "levine.yaml", "basement_fixed.map.yaml"):
        text = (DATA / "rosmaps" / name).read_text()
        image = "map.png" if "png" in text.split("image:")[1].split("\n")[0] else "map.pgm"
        lines = [f"image: {image}" if l.startswith("image:") else l for l in text.splitlines()]
        put("ros_yaml", name, "\n".join(lines) + "\n")
    base = ("image: map.pgm\nresolution: 0.1\norigin: [-1.5, 2.0, 0.3]\nnegate: {neg}\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    put("ros_yaml", "negate.yaml", base.format(neg=1))
    put("ros_yaml", "scale.yaml", base.format(neg=0) + "mode: scale\n")
    put("ros_yaml", "raw.yaml", base.format(neg=0).replace("map.pgm", "map.png") + "mode: raw\n")
    put("ros_yaml", "flow.yaml", "{image: map.pgm, resolution: 0.05, origin: [0, 0, 0], negate: 0, "
        "occupied_thresh: 0.65, free_thresh: 0.25}\n")

    # Moving AI maps: the small public ones, and a CRLF variant.
    for name in ("maze-32-32-2.map", "arena.map", "random-64-64-20.map"):
        put("movingai_map", name, (DATA / "movingai" / name).read_bytes())
    put("movingai_map", "crlf.map", b"type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@G\r\nSOT\r\n")

    # HouseExpo plans: the small public ones, and hand-made variants.
    for name in ("1f99717550c31ae321ca2313edceedcc.json", "75555d2f4a69546c4c811f85bac572d9.json",
                 "house_expo_room_0000.json"):
        put("houseexpo", name, (DATA / "houseexpo" / name).read_bytes())
    put("houseexpo", "square.json", '{"verts": [[0, 0], [1, 0], [1, 1], [0, 1]]}')
    put("houseexpo", "bbox.json", '{"verts": [[0, 0], [2.5, 0], [2.5, 1.2], [0.4, 1.2]], '
        '"bbox": {"min": [0, 0], "max": [2.5, 1.2]}, "room_category": {"kitchen": [[0, 0, 1, 1]]}}')
    put("houseexpo", "notch.json", '{"verts": [[0, 0], [3, 0], [3, 2], [1.5, 2], [1.5, 1], '
        '[1.4, 1], [1.4, 2], [0, 2]]}')

    # Scenarios: the first problems of public files.
    for name in ("arena.map.scen", "maze-32-32-2-even-1.scen", "Berlin_0_256.map.scen"):
        lines = (DATA / "movingai" / name).read_text().splitlines(keepends=True)
        put("scen", name, "".join(lines[:12]))
    put("scen", "version10_crlf.scen", "version 1.0\r\n0\tarena.map\t49\t49\t1\t11\t1\t12\t1\r\n\r\n")

    # Configs: ours (configs/), and one naming the fixture map file.
    for name in ("example.toml", "beyond_dev_classic.toml", "paper_params.toml"):
        put("config", name, (ROOT / "configs" / name).read_text())
    put("config", "files.toml",
        'name = "files"\nepisodes = 2\nstart = "per-episode"\n\n[world]\nsensor = "circle"\n'
        'radius = 2\nconnectivity = 8\nreplan = "receding"\n\n[[map_sets]]\nname = "fixture"\n'
        'base_seed = 3\nfiles = ["map.map"]\n\n[[planners]]\nname = "near"\nplanner = "nearest"\n'
        '\n[[planners]]\nname = "paper"\nplanner = "paper"\nalpha = 1\nbeta = 2\nN = 5\nk = 2\n')

    # .npy: each element type and shape kind the datasets use.
    put("npy", "u1_2d.npy", npy("|u1", (2, 3), bytes(range(6))))
    put("npy", "i4_1d.npy", npy("<i4", (3,), struct.pack("<3i", -1, 0, 7)))
    put("npy", "f4_1d.npy", npy("<f4", (2,), struct.pack("<2f", 1.5, -2.0)))
    put("npy", "f4_0d.npy", npy("<f4", (), struct.pack("<f", 3.0)))
    put("npy", "u1_empty.npy", npy("|u1", (0, 625), b""))

    # Model cards: ours.
    put("model_card", "h3_d40_T1.card.json", (ROOT / "models" / "h3_d40_T1.card.json").read_text())
    put("model_card", "torchscript.card.json",
        (ROOT / "tests" / "learn" / "data" / "tiny_torchscript.card.json").read_text())
    put("model_card", "v1.card.json", json.dumps(
        {"format": "scout-cnn", "d": 20, "architecture": {"channels": [8, 16, 16], "hidden": 64}}))

    # Cost-to-go models: small valid networks of the older layout (392 features).
    f = 392
    small = {"format": "scout-ctg", "version": 1, "features": f,
             "input_mean": [0.0] * f, "input_std": [1.0] * f,
             "layers": [{"weight": [[0.5 if i % 97 == 0 else 0 for i in range(f)],
                                    [0] * (f - 1) + [1]], "bias": [0, 1]},
                        {"weight": [[1, -1]], "bias": [0.25]}],
             "output_scale": 2.0, "output_shift": -1.0, "card": {"made_by": "fuzz/make_seeds.py"}}
    put("cost_to_go_model", "small.json", json.dumps(small, separators=(",", ":")))
    small["layers"] = small["layers"][:1]
    small["layers"][0]["weight"] = small["layers"][0]["weight"][:1]
    small["layers"][0]["bias"] = [0]
    put("cost_to_go_model", "one_layer.json", json.dumps(small, separators=(",", ":")))
    # The current layout (402 features, with the decision features), two layers.
    f = 402
    wide = {"format": "scout-ctg", "version": 1, "features": f,
            "input_mean": [0.0] * f, "input_std": [1.0] * f,
            "layers": [{"weight": [[0.5 if i in (6, 398, 401) else 0 for i in range(f)],
                                   [0] * (f - 1) + [1]], "bias": [0, 1]},
                       {"weight": [[1, -1]], "bias": [0.25]}],
            "output_scale": 2.0, "output_shift": -1.0, "card": {"made_by": "fuzz/make_seeds.py"}}
    put("cost_to_go_model", "decision_features.json", json.dumps(wide, separators=(",", ":")))

    # Results databases: a small finished experiment, vacuumed to small pages.
    db = pathlib.Path(sys.argv[1])
    for page in (512, 1024):
        target = OUT / "results_db" / f"tiny_p{page}.sqlite"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(db, target)
        con = sqlite3.connect(target)
        con.execute("PRAGMA journal_mode=DELETE")
        con.execute(f"PRAGMA page_size={page}")
        con.execute("VACUUM")
        con.close()


if __name__ == "__main__":
    main()
