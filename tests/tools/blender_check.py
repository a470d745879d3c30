# Imports `gac export`'s glTF and BVH into Blender (headless) and checks them against the
# CSV of the same animation:
#   blender -b --factory-startup --python blender_check.py -- GLTF BVH CSV FPS
# glTF: one object per body (plus the ground), one action per moving body over the clip's
# frame range, every body's world position at the middle frame. BVH: an armature with one
# bone per joint, the action's frame range, the root bone's head and every leaf's body
# origin (its bone's tail, or head) at the middle frame. Blender is Z up: GAC's (x, y, z) is (x, -z, y).
# Prints PASS or the first FAIL; exits 0 or 1.
import builtins
import csv
import sys

import bpy

# Debian 12's Python 3.11 and numpy 1.24 are newer than Blender 3.4's importers expect.
_open = builtins.open
def _open_without_u(file, mode="r", *args, **kwargs):  # the BVH importer opens with "rU"
    return _open(file, mode.replace("U", ""), *args, **kwargs)
builtins.open = _open_without_u
import numpy
if not hasattr(numpy, "bool"):  # the glTF importer uses numpy.bool, gone in numpy 1.24
    numpy.bool = bool

TOLERANCE = 1e-3
gltf_path, bvh_path, csv_path, fps = sys.argv[sys.argv.index("--") + 1:]
fps = int(fps)
failures = []

def check(condition, message):
    if not condition:
        failures.append(message)

def blender_point(x, y, z):
    return (x, -z, y)

def close(a, b):
    return max(abs(p - q) for p, q in zip(a, b)) <= TOLERANCE

rows = list(csv.DictReader(_open(csv_path)))
frames = len(rows)
middle = frames // 2
bodies = [name[:-2] for name in rows[0] if name.endswith("_x") and name != "com_x"]
def csv_position(row, body):
    return blender_point(float(row[body + "_x"]), float(row[body + "_y"]), float(row[body + "_z"]))

# glTF: times in seconds become frames at the scene's rate, from frame 0.
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = fps
bpy.ops.import_scene.gltf(filepath=gltf_path)
names = sorted(o.name for o in scene.objects if o.type == "MESH")
check(names == sorted(bodies + ["ground"]), "glTF objects %s, want the bodies %s and the ground" % (names, bodies))
moving = [o for o in scene.objects if o.animation_data and o.animation_data.action]
check(len(moving) > 0, "no animated object")
for o in moving:
    start, end = o.animation_data.action.frame_range
    check((start, end) == (0, frames - 1), "%s's action spans %s..%s, want 0..%d" % (o.name, start, end, frames - 1))
scene.frame_set(middle)
for body in bodies:
    got = tuple(scene.objects[body].matrix_world.translation)
    want = csv_position(rows[middle], body)
    check(close(got, want), "glTF %s at frame %d is at %s, the CSV says %s" % (body, middle, got, want))
print("glTF: %d objects, %d actions of frames 0..%d" % (len(names), len(moving), frames - 1))

# BVH: frame k of the file is Blender frame k + 1; the file is Y up like GAC.
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
bpy.ops.import_anim.bvh(filepath=bvh_path, update_scene_fps=True, axis_forward="-Z", axis_up="Y")
armatures = [o for o in scene.objects if o.type == "ARMATURE"]
check(len(armatures) == 1, "want one armature, got %d" % len(armatures))
armature = armatures[0]
joints = [line.split()[1] for line in _open(bvh_path) if line.split()[:1] in (["ROOT"], ["JOINT"])]
bones = [b.name for b in armature.data.bones]
check(sorted(bones) == sorted(joints), "bones %s, joints %s" % (bones, joints))
start, end = armature.animation_data.action.frame_range
check((start, end) == (1, frames), "BVH action spans %s..%s, want 1..%d" % (start, end, frames))
check(round(scene.render.fps / scene.render.fps_base) == fps, "scene rate %s" % scene.render.fps)
def bone_point(name, end):
    bone = armature.pose.bones[name]
    return tuple(armature.matrix_world @ (bone.tail if end == "tail" else bone.head))
root = joints[0]
leaves = [b.name for b in armature.data.bones if not b.children]
# A leaf's body origin is its bone's tail (the End Site), or its head where the joint turns
# about the body's origin itself: tell which in the first frame, then check the middle one.
scene.frame_set(1)
ends = {leaf: "tail" if close(bone_point(leaf, "tail"), csv_position(rows[0], leaf)) else "head" for leaf in leaves}
scene.frame_set(middle + 1)
got = bone_point(root, "head")
check(close(got, csv_position(rows[middle], root)), "BVH root %s at %s, the CSV says %s" % (root, got, csv_position(rows[middle], root)))
for leaf in leaves:
    got = bone_point(leaf, ends[leaf])
    want = csv_position(rows[middle], leaf)
    check(close(got, want), "BVH leaf %s's bone %s is at %s, the CSV says %s" % (leaf, ends[leaf], got, want))
print("BVH: %d bones, frames 1..%d, root %s and %d leaves where the CSV has them" % (len(bones), frames, root, len(leaves)))

for failure in failures:
    print("FAIL:", failure)
print("PASS" if not failures else "FAILED")
sys.stdout.flush()
sys.exit(1 if failures else 0)
