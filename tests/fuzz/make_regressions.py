# Writes the hand-made reproducers of issue 11's classes into regressions/ (run once, from anywhere;
# the files are what is committed). Findings of the fuzzer are added beside them as they are, not
# through this script (README.md, "Sanitizers and fuzzing").
import base64, json, struct, copy, os
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "regressions")

def f32(*v): return struct.pack("<%df" % len(v), *v)

# A three-joint chain (Hips -> Spine -> Head), one skinned quad strip of 6 vertices.
pos = [(-0.1,0,0),(0.1,0,0),(-0.1,0.5,0),(0.1,0.5,0),(-0.1,1.0,0),(0.1,1.0,0)]
joints = [(0,0,0,0),(0,0,0,0),(1,0,0,0),(1,0,0,0),(2,0,0,0),(2,0,0,0)]
weights = [(1,0,0,0)]*6
idx = [0,1,2, 1,3,2, 2,3,4, 3,5,4]
def ibm(y): return f32(1,0,0,0, 0,1,0,0, 0,0,1,0, 0,-y,0,1)
blob = b"".join(f32(*p) for p in pos)                  # 72 bytes
blob += b"".join(struct.pack("<4B", *j) for j in joints)  # 24
blob += b"".join(f32(*w) for w in weights)              # 96
blob += struct.pack("<12H", *idx)                       # 24
blob += ibm(0) + ibm(0.5) + ibm(1.0)                    # 192
views = [(0,72),(72,24),(96,96),(192,24),(216,192)]
base = {
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0, 3]}],
  "nodes": [{"name": "Hips", "children": [1]},
            {"name": "Spine", "translation": [0, 0.5, 0], "children": [2]},
            {"name": "Head", "translation": [0, 0.5, 0]},
            {"name": "Body", "mesh": 0, "skin": 0}],
  "skins": [{"joints": [0, 1, 2], "inverseBindMatrices": 4}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}, "indices": 3}]}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 6, "type": "VEC3", "min": [-0.1,0,0], "max": [0.1,1,0]},
    {"bufferView": 1, "componentType": 5121, "count": 6, "type": "VEC4"},
    {"bufferView": 2, "componentType": 5126, "count": 6, "type": "VEC4"},
    {"bufferView": 3, "componentType": 5123, "count": 12, "type": "SCALAR"},
    {"bufferView": 4, "componentType": 5126, "count": 3, "type": "MAT4"}],
  "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": l} for o, l in views],
  "buffers": [{"byteLength": len(blob),
               "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
}

def put(name, doc):
    with open(os.path.join(out, name), "w") as f: json.dump(doc, f, separators=(",", ":"))

def variant(name, edit):
    d = copy.deepcopy(base); edit(d); put(name, d)

def glb(doc, bin_bytes=b""):
    j = json.dumps(doc, separators=(",", ":")).encode()
    j += b" " * (-len(j) % 4)
    body = struct.pack("<II", len(j), 0x4E4F534A) + j
    if bin_bytes:
        bin_bytes += b"\0" * (-len(bin_bytes) % 4)
        body += struct.pack("<II", len(bin_bytes), 0x004E4942) + bin_bytes
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body

put("chain_skinned_ok.gltf", base)  # the template itself: loads (a small seed for the fuzzer)

def buffer_uri(uri, length=4096):
    def e(d): d["buffers"][0] = {"uri": uri, "byteLength": length}
    return e
variant("uri_dotdot_canary.gltf", buffer_uri("../canary.bin"))
variant("uri_dotdot_deep.gltf", buffer_uri("sub/../../../../../../etc/passwd"))
variant("uri_percent_dotdot.gltf", buffer_uri("%2e%2e/canary.bin"))
variant("uri_absolute.gltf", buffer_uri("/etc/passwd"))
variant("uri_file_scheme.gltf", buffer_uri("file:///etc/passwd"))
variant("uri_http_scheme.gltf", buffer_uri("http://example.invalid/buffer.bin"))
variant("uri_fifo.gltf", buffer_uri("fifo.bin"))
variant("uri_device.gltf", buffer_uri("sub/../../../../../../dev/zero"))
variant("uri_directory.gltf", buffer_uri("folder.bin"))
variant("uri_symlink_out.gltf", buffer_uri("link.bin"))
variant("uri_nul.gltf", buffer_uri("buffer.bin%00.txt"))
variant("uri_data_wrong_type.gltf", buffer_uri("data:text/plain;base64,AAAA", 3))
variant("uri_data_short.gltf", buffer_uri("data:application/octet-stream;base64,AAAA", 4096))
variant("image_uri_fifo.gltf", lambda d: d.update(images=[{"uri": "fifo.bin"}]))
variant("image_uri_dotdot.gltf", lambda d: d.update(images=[{"uri": "../canary.bin"}]))
# Real external buffer beside the input (4096 bytes of a byte pattern): garbage floats and indices.
variant("external_buffer_garbage.gltf", buffer_uri("buffer.bin"))
variant("accessor_past_buffer.gltf", lambda d: d["accessors"][0].update(count=100000))
variant("accessor_huge_count.gltf", lambda d: d["accessors"][0].update(count=4294967295))
variant("accessor_offset_past_view.gltf", lambda d: d["accessors"][0].update(byteOffset=4000))
variant("view_past_buffer.gltf", lambda d: d["bufferViews"][4].update(byteLength=1 << 30))
variant("view_stride_huge.gltf", lambda d: d["bufferViews"][0].update(byteStride=252))
variant("indices_past_vertices.gltf", lambda d: d["accessors"][3].update(bufferView=2, componentType=5125, count=24))
variant("ibm_wrong_type.gltf", lambda d: d["accessors"][4].update(type="VEC3"))
variant("ibm_short.gltf", lambda d: d["accessors"][4].update(count=1))
variant("joints_wrong_component.gltf", lambda d: d["accessors"][1].update(componentType=5126))
variant("skin_joint_out_of_range.gltf", lambda d: d["skins"][0].update(joints=[0, 1, 99]))
variant("skin_joint_negative.gltf", lambda d: d["skins"][0].update(joints=[0, -1, 2]))
# Without inverse bind matrices the joint list was not range-checked (a fuzzer finding, stop 14).
def no_ibm_joint_out_of_range(d):
    d["skins"][0] = {"joints": [0, 1, 99]}
variant("skin_joint_out_of_range_no_ibm.gltf", no_ibm_joint_out_of_range)
variant("node_cycle.gltf", lambda d: d["nodes"][2].update(children=[0]))
variant("node_two_parents.gltf", lambda d: d["nodes"][3].update(children=[2]))
variant("node_self_child.gltf", lambda d: d["nodes"][1].update(children=[1]))
variant("empty_node.gltf", lambda d: d["nodes"].append({}))
variant("empty_scene.gltf", lambda d: d["scenes"].append({}))
variant("scene_index_out_of_range.gltf", lambda d: d.update(scene=7))
variant("empty_texture.gltf", lambda d: d.update(textures=[{}]))
variant("animations_object.gltf", lambda d: d.update(animations={}))
variant("limits_deg_empty.gltf", lambda d: d["nodes"][1].update(extras={"limits_deg": []}))
variant("limits_deg_null.gltf", lambda d: d["nodes"][1].update(extras={"limits_deg": None}))
variant("scale_negative.gltf", lambda d: d["nodes"][0].update(scale=[-1, 1, 1]))
variant("scale_zero.gltf", lambda d: d["nodes"][1].update(scale=[0, 0, 0]))
variant("rotation_not_unit.gltf", lambda d: d["nodes"][1].update(rotation=[0, 0, 0, 0]))
variant("translation_huge.gltf", lambda d: d["nodes"][1].update(translation=[0, 1e308, 0]))
variant("matrix_singular.gltf", lambda d: d["nodes"][1].update(matrix=[0]*16))

# Animations: the reader's samplers and channels.
def anim(times, values, interpolation="LINEAR", path="rotation", node=1, vtype="VEC4", count=None):
    def e(d):
        tb = f32(*times); vb = f32(*values)
        extra = tb + vb
        data = blob + extra
        d["buffers"][0] = {"byteLength": len(data),
                           "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}
        d["bufferViews"] += [{"buffer": 0, "byteOffset": len(blob), "byteLength": len(tb)},
                             {"buffer": 0, "byteOffset": len(blob) + len(tb), "byteLength": len(vb)}]
        d["accessors"] += [{"bufferView": 5, "componentType": 5126, "count": len(times), "type": "SCALAR"},
                           {"bufferView": 6, "componentType": 5126, "count": count or len(values) // 4, "type": vtype}]
        d["animations"] = [{"name": "a", "samplers": [{"input": 5, "output": 6, "interpolation": interpolation}],
                            "channels": [{"sampler": 0, "target": {"node": node, "path": path}}]}]
    return e
variant("animation_ok.gltf", anim([0, 1], [0, 0, 0, 1, 0, 0.3826834, 0, 0.9238795]))
variant("animation_times_backwards.gltf", anim([1, 0], [0, 0, 0, 1, 0, 0, 0, 1]))
variant("animation_time_nan.gltf", anim([0, float("nan")], [0, 0, 0, 1, 0, 0, 0, 1]))
variant("animation_time_inf.gltf", anim([0, float("inf")], [0, 0, 0, 1, 0, 0, 0, 1]))
variant("animation_output_short.gltf", anim([0, 1, 2], [0, 0, 0, 1]))
variant("animation_output_claims_more.gltf", anim([0, 1], [0, 0, 0, 1, 0, 0, 0, 1], count=1000))
variant("animation_cubicspline_short.gltf", anim([0, 1], [0, 0, 0, 1, 0, 0, 0, 1], interpolation="CUBICSPLINE"))
variant("animation_zero_quaternion.gltf", anim([0, 1], [0, 0, 0, 0, 0, 0, 0, 0]))
variant("animation_node_out_of_range.gltf", anim([0, 1], [0, 0, 0, 1, 0, 0, 0, 1], node=42))
variant("animation_wrong_type.gltf", anim([0, 1], [0, 0, 0, 1, 0, 0, 0, 1], vtype="VEC3"))

# JSON: deep nesting (the issue's 15,000 levels in extras), and top-level members of the wrong kind.
deep = '{"asset":{"version":"2.0"},"extras":{"x":' + "[" * 15000 + "]" * 15000 + "}}"
open(os.path.join(out, "json_deep_nesting.gltf"), "w").write(deep)
open(os.path.join(out, "json_deep_objects.gltf"), "w").write('{"asset":{"version":"2.0"},"extensions":' + '{"a":' * 5000 + "1" + "}" * 5001)
open(os.path.join(out, "json_truncated.gltf"), "w").write(json.dumps(base)[:700])
open(os.path.join(out, "json_nodes_string.gltf"), "w").write('{"asset":{"version":"2.0"},"nodes":"x"}')
open(os.path.join(out, "json_only_brace.gltf"), "w").write("{")

# glb containers: cut, lying lengths, a BIN chunk instead of a data URI.
bin_doc = copy.deepcopy(base); bin_doc["buffers"] = [{"byteLength": len(blob)}]
good = glb(bin_doc, blob)
open(os.path.join(out, "glb_ok.glb"), "wb").write(good)
open(os.path.join(out, "glb_header_only.glb"), "wb").write(good[:12])
open(os.path.join(out, "glb_truncated.glb"), "wb").write(good[:len(good) // 2])
open(os.path.join(out, "glb_length_lies.glb"), "wb").write(good[:8] + struct.pack("<I", 0xFFFFFFFF) + good[12:])
open(os.path.join(out, "glb_json_length_lies.glb"), "wb").write(good[:12] + struct.pack("<I", 0xFFFFFFF0) + good[16:])
j_len = struct.unpack("<I", good[12:16])[0]
at = 20 + j_len
open(os.path.join(out, "glb_bin_length_lies.glb"), "wb").write(good[:at] + struct.pack("<I", 0x7FFFFFFF) + good[at + 4:])
open(os.path.join(out, "glb_version_1.glb"), "wb").write(good[:4] + struct.pack("<I", 1) + good[8:])
bin_short = copy.deepcopy(bin_doc); bin_short["buffers"] = [{"byteLength": 1 << 20}]
open(os.path.join(out, "glb_buffer_longer_than_bin.glb"), "wb").write(glb(bin_short, blob))
open(os.path.join(out, "not_gltf.bin"), "wb").write(b"\x00\x01PK\x03\x04 not a glTF file")
open(os.path.join(out, "empty_input"), "wb").write(b"")
