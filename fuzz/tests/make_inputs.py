#!/usr/bin/env python3
"""Writes the hand-made regression inputs of fuzz/tests/inputs/
(the ones the fuzzers found are copied there as they were saved). Each is in
the format of its fuzz target (fuzz/harness.h): a mode byte, then the bytes."""
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "inputs")
BED_KEY = b"dem bed key for fuzzing: container [0 0 0] [0.1 0.1 0.1]"


def u64(v): return struct.pack("<Q", v)
def i64(v): return struct.pack("<q", v)
def f64(*v): return struct.pack("<%dd" % len(v), *v)
def string(b): return u64(len(b)) + b


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


# ---- bed cache: mode 1 = the checksum is appended by the harness.
def bed_body(n, meta, particles=b""):
    return b"SCBED001" + u64(len(BED_KEY)) + BED_KEY + u64(n) + f64(*meta) + particles

# n = 2^60: 10 * n * 8 wraps to 0, so the size check passed and load_bed
# tried to allocate 2^60 doubles per array (std::length_error escaped).
write("bed_cache_count_overflow.bin", b"\x01" + bed_body(1 << 60, (0.1, 0.6, 0.3, 1.0, 2.0)))
# poured = NaN: static_cast<int>(NaN) is undefined behaviour.
write("bed_cache_nan_poured.bin", b"\x01" + bed_body(0, (0.1, 0.6, 0.3, 1.0, float("nan"))))
# No particles: memcpy from a null pointer (undefined behaviour) for each array.
write("bed_cache_empty.bin", b"\x01" + bed_body(0, (0.1, 0.6, 0.3, 1.0, 2.0)))
# A key length that wraps off + klen around: the key compare read far past the buffer.
write("bed_cache_key_length_wrap.bin",
      b"\x01" + b"SCBED001" + u64((1 << 64) - 15) + BED_KEY + u64(0) + f64(0, 0, 0, 0, 0))


# ---- checkpoints: mode 1 = the harness writes a valid header and checksum.
# The small world of fuzz/harness.h: 3 bodies, 2 joints, series/com.csv.
def body_state(motion=2, kinematic=0, value=0.0):
    s = f64(*([value] * 3 + [1, 0, 0, 0] + [0] * 6))   # position, quaternion, velocities
    s += f64(1, 0, 0, 0, 1, 0, 0, 0, 1)                 # basis
    s += bytes([kinematic]) + struct.pack("<i", motion)
    s += f64(0, 0, 0) + f64(0, 0, 0)                    # last force, torque
    return s


def payload(bodies=None, series=((b"com.csv", 0),), time_s=0.5, step=500):
    p = string(b"name: fuzz\n") + f64(time_s) + i64(step)
    bodies = bodies or [body_state() for _ in range(3)]
    p += u64(len(bodies)) + b"".join(bodies)
    p += u64(2) + f64(0.1, 0.0) + f64(-0.1, 0.0)
    p += u64(len(series)) + b"".join(string(n) + i64(s) for n, s in series)
    p += u64(0)
    return b"\x01" + p

# A series name with "..": load_state cut back (truncated) a file outside the run.
write("checkpoint_series_traversal.bin", payload(series=((b"../victim.txt", 0),)))
# A series longer than its file: ftruncate padded the CSV with zero bytes.
write("checkpoint_series_grows.bin", payload(series=((b"com.csv", 1 << 40),)))
# Motion mode 7 is no MotionMode (undefined behaviour in the switch).
write("checkpoint_bad_motion.bin", payload(bodies=[body_state(), body_state(motion=7), body_state()]))
# A bool byte of 2 (undefined behaviour when read as bool).
write("checkpoint_bad_bool.bin", payload(bodies=[body_state(kinematic=2)] + [body_state()] * 2))
# NaN positions would go into Bullet's broadphase.
write("checkpoint_nan_body.bin", payload(bodies=[body_state(value=float("nan"))] + [body_state()] * 2))
# A negative step made the run loop take 2^63 steps.
write("checkpoint_negative_step.bin", payload(step=-(1 << 62)))
