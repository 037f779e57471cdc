#!/usr/bin/env python3
"""Writes the seed corpora fuzz/corpus/<target>/ (small hand-made inputs, a few
hundred bytes each; the example config files are copied). Run from anywhere:
  python3 fuzz/make_corpus.py
The outputs are committed; rerun only when a format gains a feature."""
import math
import os
import shutil
import struct
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "fuzz", "corpus")


def put(target, name, data):
    folder = os.path.join(CORPUS, target)
    os.makedirs(folder, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def points(n=20):
    return [(0.01 * i, 0.02 * (i % 5), 0.5 + 0.001 * i) for i in range(n)]


def lzf_literals(data):
    """LZF stream of literal runs only (valid input for any LZF decoder)."""
    out = bytearray()
    for at in range(0, len(data), 32):
        chunk = data[at:at + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def pcd():
    pts = points()
    head = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\n"
            "COUNT 1 1 1 1\nWIDTH 20\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 20\n")
    rows = "".join("%g %g %g %d\n" % (x, y, z, (i * 12345) & 0xFFFFFF)
                   for i, (x, y, z) in enumerate(pts))
    put("pcd", "ascii_rgb.pcd", head + "DATA ascii\n" + rows)
    body = b"".join(struct.pack("<fffI", x, y, z, i * 999) for i, (x, y, z) in enumerate(pts))
    put("pcd", "binary_rgb.pcd", (head + "DATA binary\n").encode() + body)
    # binary_compressed: fields stored one after another (structure of arrays).
    soa = b"".join(struct.pack("<20f", *[p[k] for p in pts]) for k in range(3))
    soa += struct.pack("<20I", *range(20))
    comp = lzf_literals(soa)
    put("pcd", "binary_compressed.pcd",
        (head + "DATA binary_compressed\n").encode() + struct.pack("<II", len(comp), len(soa)) + comp)
    org = ("VERSION .7\nFIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\n"
           "TYPE F F F F F F\nCOUNT 1 1 1 1 1 1\nWIDTH 5\nHEIGHT 4\nPOINTS 20\nDATA ascii\n")
    org += "".join("%g %g %g 0 0 1\n" % p if i % 7 else "nan nan nan nan nan nan\n"
                   for i, p in enumerate(pts))
    put("pcd", "organized_normals.pcd", org)
    put("pcd", "double_count.pcd",
        "VERSION 0.7\nFIELDS x y z extra\nSIZE 8 8 8 4\nTYPE F F F I\nCOUNT 1 1 1 2\n"
        "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3 4 5\n6 7 8 9 10\n")


def ply():
    pts = points(12)
    head = "ply\nformat %s 1.0\ncomment seed\nelement vertex 12\nproperty float x\n" \
           "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n" \
           "property uchar blue\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
    rows = "".join("%g %g %g %d %d %d\n" % (x, y, z, i, 2 * i, 3 * i) for i, (x, y, z) in
                   enumerate(pts))
    put("ply", "ascii_faces.ply", head % "ascii" + rows + "3 0 1 2\n4 3 4 5 6\n")
    for name, order in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
        body = b"".join(struct.pack(order + "fffBBB", x, y, z, i, i, i) for i, (x, y, z) in
                        enumerate(pts))
        body += struct.pack(order + "B3i", 3, 0, 1, 2) + struct.pack(order + "B4i", 4, 3, 4, 5, 6)
        put("ply", name + ".ply", (head % name).encode() + body)
    put("ply", "double_normals.ply",
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
        "property double z\nproperty float nx\nproperty float ny\nproperty float nz\n"
        "property float red\nproperty float green\nproperty float blue\nend_header\n"
        "0 0 0 0 0 1 0.5 0.5 0.5\n1 1 1 1 0 0 1 0 0\n")


def meshes():
    cube = "# cube\no cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\n" \
           "v 0 1 1\nvt 0 0\nvn 0 0 1\ns off\nusemtl m\nf 1 2 3 4\nf 5/1 6/1 7/1 8/1\n" \
           "f 1//1 2//1 6//1 5//1\nf 2/1/1 3/1/1 7/1/1 6/1/1\nf -8 -4 -1 -5\nf 4 8 7 3\n"
    put("obj", "cube.obj", cube)
    put("obj", "relative.obj", "v 0 0 0 1\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nf 1 1 2\n")
    tetra = [((0, 0, 0), (1, 0, 0), (0, 1, 0)), ((0, 0, 0), (0, 1, 0), (0, 0, 1)),
             ((0, 0, 0), (0, 0, 1), (1, 0, 0)), ((1, 0, 0), (0, 1, 0), (0, 0, 1))]
    text = "solid tetra\n"
    for tri in tetra:
        text += " facet normal 0 0 1\n  outer loop\n" + "".join(
            "   vertex %g %g %g\n" % v for v in tri) + "  endloop\n endfacet\n"
    put("stl", "ascii.stl", text + "endsolid tetra\n")
    body = b"header".ljust(80, b" ") + struct.pack("<I", len(tetra))
    for tri in tetra:
        body += struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *v) for v in tri) + b"\0\0"
    put("stl", "binary.stl", body)


def bvh():
    hierarchy = ("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition "
                 "Zposition Zrotation Xrotation Yrotation\n  JOINT rIndex1\n  {\n    OFFSET 0 10 0\n"
                 "    CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT rIndex3\n    {\n"
                 "      OFFSET 0 5 0\n      CHANNELS 3 Zrotation Yrotation Xrotation\n"
                 "      End Site\n      {\n        OFFSET 0 3 0\n      }\n    }\n  }\n"
                 "  JOINT rThumb3\n  {\n    OFFSET 4 4 0\n    CHANNELS 3 Xrotation Yrotation "
                 "Zrotation\n  }\n}\n")
    rows = "".join(" ".join("%g" % (0.5 * f + c) for c in range(15)) + "\n" for f in range(3))
    put("bvh", "hand.bvh", hierarchy + "MOTION\nFrames: 3\nFrame Time: 0.0333333\n" + rows)
    put("bvh", "leap_rest_row.bvh", hierarchy + "MOTION\nFrames: 2\nFrame Time: 0.01\n" +
        " ".join(["0"] * 15) + "\n" + rows)
    put("bvh", "rigid.bvh", "HIERARCHY\nROOT cup\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition "
        "Yposition Zposition Xrotation Yrotation Zrotation\nEnd Site\n{\nOFFSET 0 0 1\n}\n}\n"
        "MOTION\nFrames: 2\nFrame Time: 0.5\n1 2 3 10 20 30 4 5 6 40 50 60\n")


def rtde():
    def pkg(kind, payload=b""):
        return struct.pack(">HB", len(payload) + 3, ord(kind)) + payload

    def text(s):
        return s.encode()

    data = struct.pack(">B", 1) + struct.pack(">d", 1.5) + struct.pack(">6d", *range(6)) * 4 + \
        struct.pack(">iid", 7, 1, 1.0) + struct.pack(">I", 2)
    packages = {
        "version_request": pkg("V", struct.pack(">H", 2)),
        "version_reply": pkg("V", b"\x01"),
        "controller_version": pkg("v", struct.pack(">4I", 5, 11, 1, 108318)),
        "text_message": pkg("M", b"\x05hello\x04rtde\x02"),
        "setup_outputs_request": pkg("O", struct.pack(">d", 125) + text(
            "timestamp,actual_q,actual_qd,target_q,actual_TCP_pose,robot_mode,safety_mode,"
            "speed_scaling,runtime_state")),
        "setup_outputs_reply": pkg("O", b"\x01" + text(
            "DOUBLE,VECTOR6D,VECTOR6D,VECTOR6D,VECTOR6D,INT32,INT32,DOUBLE,UINT32")),
        "setup_inputs_request": pkg("I", text("input_int_register_24,input_double_register_24")),
        "setup_inputs_reply": pkg("I", b"\x02" + text("INT32,NOT_FOUND")),
        "data_package": pkg("U", data),
        "start": pkg("S", b"\x01"),
        "pause": pkg("P", b"\x00"),
    }
    for name, bytes_ in packages.items():
        put("rtde", name, b"\x3f" + bytes_)  # one read for the whole package
    put("rtde", "stream_split_reads", b"\x04" + b"".join(packages.values()))


def primary():
    def frame(kind, body):
        return struct.pack(">iB", len(body) + 5, kind) + body

    mode = struct.pack(">Q", 123456) + bytes([1, 1, 1, 0, 0, 1, 0]) + struct.pack(">bB", 7, 0) + \
        struct.pack(">3d", 1.0, 0.5, 1.0) + b"\0"
    joints = b"".join(struct.pack(">3d4fB", 0.1 * j, 0.1 * j, 0.0, 0, 48, 32, 0, 253)
                      for j in range(6))
    cart = struct.pack(">12d", 0.4, 0.1, 0.3, 0, 3.14, 0, 0, 0, 0, 0, 0, 0)
    state = frame(16, frame(0, mode) + frame(1, joints) + frame(4, cart) + frame(3, b"\0" * 8))
    name = b"URControl"
    version = frame(20, struct.pack(">QbB", 1, -2, 3) + bytes([len(name)]) + name +
                    struct.pack(">BBii", 5, 12, 0, 1234) + b"01-01-2024")
    other_message = frame(20, struct.pack(">QbB", 1, -2, 6) + b"text")
    put("primary", "robot_state", b"\x3f" + state)
    put("primary", "version", b"\x3f" + version)
    put("primary", "stream_split_reads", b"\x06" + version + state + other_message + state)


def external_control():
    def ints(*values):
        return struct.pack(">%di" % len(values), *values)

    reverse = ints(100, 0, 0, 0, 0, 0, 0, 3)
    forward_start = ints(100, 1, 3, 0, 0, 0, 0, 3)
    script = ints(1, 1500000, 0, 0, 0, *([0] * 23))
    def point(q, qd, kind, duration_s):
        return ints(*[int(v * 1e6) for v in q], *[int(v * 1e6) for v in qd], *([0] * 6), kind,
                    int(duration_s * 1e6), 0)
    traj = point([0, -1.57, 1.57, -1.57, -1.57, 0], [0] * 6, 0, 0.5) + \
        point([0.1, -1.5, 1.5, -1.5, -1.5, 0.1], [0.1] * 6, 2, 0.5) + \
        point([0.2, -1.4, 1.4, -1.4, -1.4, 0.2], [0] * 6, 2, 1.0)
    put("external_control", "servoj", reverse + script)
    put("external_control", "trajectory", forward_start + script + traj)


def grippers():
    for var, reply in ((2, "POS 128"), (8, "OBJ 3"), (6, "STA 3"), (7, "FLT ?"), (0, "ACT 1\n")):
        put("robotiq_reply", "%s" % reply.split()[0].lower(), bytes([var]) + reply.encode())
    put("robotiq_sim", "activate_and_close",
        "SET ACT 1\nGET STA\nSET GTO 1 POS 255 SPE 255 FOR 100\nGET POS\nGET OBJ\nGET PRE\n"
        "GET FLT\nSET ATR 0 ARD 0\nGET SPE\nGET FOR\nGET GTO\nGET ACT\n")
    put("robotiq_sim", "fault", "SET ACT 0\nSET GTO 1\nGET FLT\nSET POS 300\nGET XYZ\nbad\n")


def ur_script():
    put("ur_script", "program",
        b"\x07def graspd_program():\r\n  textmsg(\"hi\")\n  movej([0,0,0,0,0,0])\nend\n"
        b"set_digital_out(1, True)\n   \nsec s():\n  x = 1\nend\n")


def configs():
    put("cell_config", "minimal.yaml",
        "robot_name: cell_a\narms:\n  - name: left\n    model: ur5e\n    rtde_port: 30004\n"
        "    gripper_type: robotiq_2f85\n    home_q_deg: [0, -90, 90, -90, -90, 0]\n")
    # Crashed ParseCellConfig before 3cdf61a (a section as a scalar).
    put("cell_config", "regression_scalar_section.yaml",
        "robot_name: cell-1\narms:\n  - name: left\n    external_control: 50001\n")
    shutil.copy(os.path.join(ROOT, "robot_bridge", "bridge", "cell.example.yaml"),
                os.path.join(CORPUS, "cell_config", "cell.example.yaml"))


def captures():
    def matrix(t):
        c, s = math.cos(t), math.sin(t)
        return [[c, 0, s, 0.3 * t], [0, 1, 0, 0.1], [-s, 0, c, 1.0], [0, 0, 0, 1]]

    import json
    frames = [{"file_path": "images/a.png", "transform_matrix": matrix(0.1)},
              {"file_path": "images/b", "transform_matrix": matrix(0.3),
               "depth_file_path": "depth/b.png"},
              {"file_path": "images/missing.png", "transform_matrix": matrix(0.5)}]
    put("transforms", "shared_intrinsics.json", json.dumps(
        {"camera_model": "OPENCV", "fl_x": 500, "fl_y": 501, "cx": 320, "cy": 240, "w": 640,
         "h": 480, "k1": 0.01, "k2": -0.001, "p1": 0, "p2": 0, "depth_unit_scale_factor": 0.001,
         "frames": frames}, indent=1))
    own = [dict(f, w=64, h=48, camera_angle_x=1.0) for f in frames[:2]]
    put("transforms", "per_frame_intrinsics.json", json.dumps({"frames": own}))
    put("arkit", "capture.json", json.dumps(
        {"format": "graspd.arkit_capture", "version": 1,
         "camera": {"width": 640, "height": 480, "fx": 500, "fy": 500, "cx": 320, "cy": 240,
                    "distortion": [0, 0, 0, 0]},
         "frames": [{"image": "images/a.png", "camera_to_world": matrix(0.2),
                     "depth": {"file": "depth/a.png", "scale_m": 0.001},
                     "feature_points": [{"id": 17, "p_W": [0.1, 0.2, 0.3]},
                                        {"id": "18446744073709551615", "p_W": [0, 0, 1]}]},
                    {"image": "images/b.jpg", "camera_to_world": sum(matrix(0.4), []),
                     "feature_points": []},
                    {"image": "images/none", "camera_to_world": matrix(0.6)}]}, indent=1))


def png(width, height, bit_depth, color_type, rows):
    """A PNG of raw rows (bytes per row), filter 0, one IDAT."""
    import zlib

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(
            ">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\0" + row for row in rows)
    return (b"\x89PNG\r\n\x1a\n" +
            chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def rgbd():
    w, h = 8, 6
    depth_u16 = b"".join(struct.pack("<H", 500 + 10 * i if i % 5 else 0) for i in range(w * h))
    depth_f32 = b"".join(struct.pack("<f", 0.5 + 0.01 * i if i % 7 else float("nan"))
                         for i in range(w * h))
    color = bytes((7 * i) % 256 for i in range(w * h * 3))
    depth_png = png(w, h, 16, 0, [b"".join(struct.pack(">H", 400 + u + 50 * v) for u in range(w))
                                  for v in range(h)])
    color_png = png(w, h, 8, 2, [b"".join(bytes((u * 30, v * 40, 128)) for u in range(w))
                                 for v in range(h)])

    def frame(depth_code, color_code, depth, colour):
        total = len(depth) + len(colour)
        ratio = (len(depth) * 255 + total - 1) // total if total else 255
        while total * ratio // 255 > len(depth):
            ratio -= 1
        return bytes([depth_code | color_code << 2, w - 1, h - 1, ratio]) + depth + colour
    put("rgbd", "u16_rgb8", frame(0, 1, depth_u16, color))
    put("rgbd", "f32_only", frame(1, 0, depth_f32, b""))
    put("rgbd", "png_png", frame(2, 2, depth_png, color_png))
    put("rgbd", "u16_png", frame(0, 2, depth_u16, color_png))


def varint(n):
    out = bytearray()
    while True:
        byte = n & 0x7F
        n >>= 7
        out.append(byte | (0x80 if n else 0))
        if not n:
            return bytes(out)


def field(number, value):
    """One protobuf field: int (varint), float (double) or bytes / str (length-delimited)."""
    if isinstance(value, float):
        return varint(number << 3 | 1) + struct.pack("<d", value)
    if isinstance(value, int):
        return varint(number << 3) + varint(value)
    if isinstance(value, str):
        value = value.encode()
    return varint(number << 3 | 2) + varint(len(value)) + value


def plan_request():
    pts = points(20)
    xyz = [field(1, "x") + field(2, 0) + field(3, 7) + field(4, 1),
           field(1, "y") + field(2, 4) + field(3, 7) + field(4, 1),
           field(1, "z") + field(2, 8) + field(3, 7) + field(4, 1)]
    data = b"".join(struct.pack("<fff", *p) for p in pts)
    cloud = field(1, "camera") + field(2, 20) + field(3, 1) + b"".join(field(4, f) for f in xyz) + \
        field(5, 12) + field(6, 240) + field(7, data)
    gripper = field(1, "parallel") + field(2, 0.08) + field(4, 0.03)
    vec = lambda x, y, z: field(1, x) + field(2, y) + field(3, z)
    workspace = field(1, "camera") + field(2, vec(-1.0, -1.0, 0.0)) + field(3, vec(1.0, 1.0, 2.0))
    put("plan_request", "packed_cloud_box", field(1, cloud) + field(5, gripper) + field(6, 2) +
        field(7, workspace) + field(10, vec(0.0, 0.0, -9.8)))
    with open(os.path.join(CORPUS, "pcd", "ascii_rgb.pcd"), "rb") as f:
        pcd_bytes = f.read()
    put("plan_request", "cloud_file_antipodal",
        field(2, field(1, "camera") + field(2, 1) + field(3, pcd_bytes)) + field(6, 3))
    with open(os.path.join(CORPUS, "rgbd", "u16_rgb8"), "rb") as f:
        raw = f.read()[4:]
    image = lambda enc, data, w=8, h=6: field(1, "camera") + field(2, w) + field(3, h) + \
        field(4, enc) + field(5, data)
    intrinsics = field(1, 8) + field(2, 6) + field(3, 50.0) + field(4, 50.0) + field(5, 4.0) + \
        field(6, 3.0)
    put("plan_request", "rgbd_generative",
        field(3, field(1, image(2, raw[:96])) + field(2, image(1, raw[96:])) +
              field(3, intrinsics)) + field(6, 4))
    put("plan_request", "scene_name", field(4, "table") + field(6, 1))


def server_config():
    put("server_config", "minimal.yaml",
        "listen_address: 127.0.0.1:50051\nplanner:\n  voxel_size_m: 0.005\n  max_grasps: 10\n"
        "limits:\n  max_concurrent_streams: 8\n  max_sessions: 4\n")
    put("server_config", "wrong_type.yaml", "planner:\n  voxel_size_m: [1, 2]\nlimits: 3\n")
    shutil.copy(os.path.join(ROOT, "server", "graspd.example.yaml"),
                os.path.join(CORPUS, "server_config", "graspd.example.yaml"))


def encode(message, text):
    """A graspd.v1 message from protobuf text format, encoded by protoc."""
    proto = os.path.join(ROOT, "proto")
    files = [os.path.join("graspd", "v1", f) for f in sorted(os.listdir(os.path.join(proto, "graspd", "v1")))
             if f.endswith(".proto")]
    return subprocess.run(["protoc", "-I", proto, "--encode=graspd.v1." + message] + files,
                          input=text.encode(), stdout=subprocess.PIPE, check=True, cwd=proto).stdout


def delimited(message, texts):
    """Messages as one stream: each preceded by its length as a varint."""
    return b"".join(varint(len(m)) + m for m in (encode(message, t) for t in texts))


def text_bytes(data):
    return '"' + "".join("\\%03o" % b for b in data) + '"'


def pick_job():
    down = "orientation { x: 1 w: 0 }"  # tool z pointing down
    grasp = lambda x, y, z: ("grasps { pose { position { x: %g y: %g z: %g } %s } opening_m: 0.06 "
                             "force_n: 40 score: 0.9 }" % (x, y, z, down))
    put("pick_job", "reachable_with_place",
        encode("PickJob", 'job_id: "j1" %s %s place_pose { position { x: 0.1 y: 0.4 z: 0.1 } %s } '
               "speed_scale: 0.5 lift_m: 0.1" % (grasp(0.4, 0.1, 0.05), grasp(0.45, 0.0, 0.05), down)))
    put("pick_job", "lift_only_defaults", encode("PickJob", grasp(0.3, -0.2, 0.08)))
    put("pick_job", "out_of_reach", encode("PickJob", grasp(2.0, 0.0, 0.05) + grasp(0.0, 0.0, -0.5)))
    put("pick_job", "nan_lift", encode("PickJob", grasp(0.4, 0.1, 0.05) + " lift_m: nan speed_scale: 1"))


def capture_request():
    w, h = 8, 6
    image = png(w, h, 8, 2, [b"".join(bytes((u * 30, v * 40, 128)) for u in range(w)) for v in range(h)])
    header = ('header { frame_id: "world" camera { intrinsics { width_px: %d height_px: %d fx_px: 10 '
              "fy_px: 10 cx_px: 4 cy_px: 3 distortion: [0.01, 0, 0, 0] } } pose_convention: %s "
              "frame_count: 2 meters_per_unit: 0.5 }")
    frame = lambda i, x: ("frame { index: %d name: \"f%d.png\" image_size_bytes: %d camera_to_world: "
                          "[1, 0, 0, %g, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] "
                          "features { id: 7 position { x: 0 y: 0 z: 2 } } }" % (i, i, len(image), x))
    half = len(image) // 2
    chunks = ["chunk: " + text_bytes(image[:half]), "chunk: " + text_bytes(image[half:])]
    put("capture_request", "two_png_frames",
        delimited("ReconstructCaptureRequest", [header % (w, h, "POSE_CONVENTION_OPENCV"),
                                                frame(0, 0.0)] + chunks + [frame(1, 0.2)] + chunks))
    depth = "".join("\\%03o" % b for b in struct.pack("<%dH" % (4 * 3), *([500] * 12)))
    put("capture_request", "opengl_with_depth",
        delimited("ReconstructCaptureRequest",
                  [(header % (w, h, "POSE_CONVENTION_OPENGL")).replace("frame_count: 2", "frame_count: 1"),
                   frame(0, 0.0)[:-1] + ' depth { width_px: 4 height_px: 3 encoding: IMAGE_ENCODING_DEPTH_U16 '
                   'depth_scale_m: 0.001 data: "%s" } }' % depth, "chunk: " + text_bytes(image)]))
    with open(os.path.join(CORPUS, "ply", os.listdir(os.path.join(CORPUS, "ply"))[0]), "rb") as f:
        ply_bytes = f.read()
    put("capture_request", "cloud",
        delimited("ReconstructCaptureRequest",
                  ['header { frame_id: "world" cloud_size_bytes: %d }' % len(ply_bytes),
                   "chunk: " + text_bytes(ply_bytes)]))


def demonstration_request():
    with open(os.path.join(CORPUS, "obj", "cube.obj"), "rb") as f:
        cube = f.read()
    pose = "pose { position { x: 0 y: 0 z: 0.5 } orientation { w: 1 } }"
    setup = ('setup { frame_id: "world" pose_source: POSE_SOURCE_MOCAP points_per_part: 200 '
             "grasp_radius_m: 0.02 contact_radius_m: 0.01 weight_by_distance: true "
             'parts { name: "a" marker_id: 1 mesh { format: MESH_FORMAT_OBJ data: %s } } '
             'parts { name: "b" marker_id: 2 mesh { format: MESH_FORMAT_OBJ data: %s } } '
             'glove { marker_id: 3 finger_names: ["thumb", "index"] } }' % (text_bytes(cube), text_bytes(cube)))
    steps = [setup]
    for i in range(3):
        steps.append("object_poses { timestamp_s: %g part_poses { part_name: \"a\" %s } "
                     "part_poses { part_name: \"b\" %s } }" % (0.1 * i, pose, pose))
        steps.append("glove_sample { timestamp_s: %g fingertips_m { x: 0 y: 0 z: 0.5 } "
                     "fingertips_m { x: 0.01 y: 0 z: 0.5 } }" % (0.1 * i + 0.05))
    steps.append("finish {}")
    put("demonstration_request", "mocap_two_parts", delimited("AnalyzeDemonstrationRequest", steps))
    w, h = 16, 12
    image = png(w, h, 8, 0, [bytes(255 if (u + v) % 4 else 0 for u in range(w)) for v in range(h)])
    put("demonstration_request", "markers_one_frame",
        delimited("AnalyzeDemonstrationRequest",
                  ['setup { camera { width_px: %d height_px: %d fx_px: 20 fy_px: 20 cx_px: 8 cy_px: 6 } '
                   'dictionary { name: "DICT_4X4_50" } parts { name: "a" marker_id: 1 marker_side_m: 0.05 '
                   "mesh { format: MESH_FORMAT_OBJ data: %s } } }" % (w, h, text_bytes(cube)),
                   "frame { timestamp_s: 0 image { encoding: IMAGE_ENCODING_PNG data: %s } }" % text_bytes(image),
                   "finish {}"]))


def rgbd_text(w=16, h=12):
    """An RgbdFrame in text format: a tabletop-like u16 depth (a box on a plane) and RGB8 colour."""
    depth = b"".join(struct.pack("<H", 600 if 5 <= u < 11 and 4 <= v < 9 else 700)
                     for v in range(h) for u in range(w))
    color = bytes((u * 15, v * 20, 90)[c] for v in range(h) for u in range(w) for c in range(3))
    image = lambda enc, data, extra="": ('{ frame_id: "camera" width_px: %d height_px: %d encoding: %s '
                                         "data: %s %s }" % (w, h, enc, text_bytes(data), extra))
    return ("depth %s color %s intrinsics { width_px: %d height_px: %d fx_px: 20 fy_px: 20 cx_px: 8 "
            "cy_px: 6 }" % (image("IMAGE_ENCODING_DEPTH_U16", depth, "depth_scale_m: 0.001"),
                            image("IMAGE_ENCODING_RGB8", color), w, h))


def session_streams():
    pose = "camera_pose { position { x: 0 y: 0 z: 0 } orientation { w: 1 } }"
    box = "target { image_box { x_px: 4 y_px: 3 width_px: 8 height_px: 7 } }"
    gripper = 'gripper { name: "parallel" max_opening_m: 0.08 min_opening_m: 0.0 }'
    put("track_grasp", "box_two_frames",
        delimited("TrackGraspRequest", ["setup { %s %s world_frame_id: \"world\" }" % (box, gripper)] +
                  ["frame { rgbd { %s } %s time_s: %g }" % (rgbd_text(), pose, t) for t in (0.0, 0.1)]))
    put("track_grasp", "class_target",
        delimited("TrackGraspRequest", ['setup { target { class_name: "cup" } }']))
    put("object_model", "box_rgbd_views",
        delimited("BuildObjectModelRequest", ["setup { %s %s max_grasps: 3 }" % (box, gripper)] +
                  ["view { rgbd { %s } %s }" % (rgbd_text(), pose)] * 2))
    pts = b"".join(struct.pack("<fff", *p) for p in points(20))
    fields = "".join('fields { name: "%s" offset_bytes: %d type: POINT_FIELD_TYPE_FLOAT32 count: 1 } '
                     % (n, 4 * i) for i, n in enumerate("xyz"))
    put("object_model", "object_id_cloud_view",
        delimited("BuildObjectModelRequest",
                  ["setup { target { object_id: 1 } }",
                   'view { cloud { frame_id: "camera" width: 20 height: 1 %s point_step_bytes: 12 '
                   "row_step_bytes: 240 data: %s } %s }" % (fields, text_bytes(pts), pose)]))


def attach():
    arm = ('arms { name: "left" model: "ur5" base_pose { position { x: 0 y: 0 z: 0 } orientation { w: 1 } } '
           'controller_address: "127.0.0.1" gripper { type: "onrobot_rg6" min_width_m: 0 max_width_m: 0.16 '
           "min_force_n: 25 max_force_n: 120 tcp_offset_m: 0.2 } workspace { frame_id: \"cell\" "
           "min_m { x: -1 y: -1 z: 0 } max_m { x: 1 y: 1 z: 1 } } }")
    put("attach", "announce_state_progress",
        delimited("AttachRequest",
                  ['announce { robot_name: "cell" frame_id: "cell" table_height_m: 0 %s }' % arm,
                   'arm_state { arm: "left" status: ARM_STATUS_READY joint_positions_rad: [0, -1.57, 1.57, '
                   "-1.57, -1.57, 0] gripper_width_m: 0.1 }",
                   "heartbeat {}",
                   'progress { job_id: "cell-1" stage: PICK_STAGE_ACCEPTED arm: "left" }',
                   'progress { job_id: "cell-1" stage: PICK_STAGE_LIFTED arm: "left" grip_detected: true }']))
    put("attach", "no_arms", delimited("AttachRequest", ['announce { robot_name: "cell" }']))


if __name__ == "__main__":
    pcd()
    ply()
    meshes()
    bvh()
    rtde()
    primary()
    external_control()
    grippers()
    ur_script()
    configs()
    captures()
    rgbd()
    plan_request()
    server_config()
    pick_job()
    capture_request()
    demonstration_request()
    session_streams()
    attach()
