#!/usr/bin/env python3
"""Copy a tidesurf DEM bed file (format version 2) with contact parameters changed, keeping
positions, velocities and contact histories. Used by the friction-angle sensitivity study
(docs/dem.md "Friction angle"); the engine itself is not touched.
usage: set_param.py IN.bin OUT.bin NAME=VALUE [NAME=VALUE ...]   e.g. mu_r=0
"""
import struct, sys, zlib

# DemParams doubles in file order (components/dem/engine/dem_io.cpp, TIDESURF_DEM_PARAM_DOUBLES).
FIELDS = ["Lx", "Ly", "ceiling", "eps_n", "eps_t", "mu_s", "mu_r", "mu_t", "beta",
          "expected_speed", "max_overlap_fraction", "k_n", "steps_per_collision", "dt", "skin",
          "overlap_stop_fraction", "energy_growth_tolerance"]
HEADER = 16 + 4 + 8 + 4  # magic, version, payload size, crc32
# Version 1 stored the raw in-memory struct: 'bool floor' (padded to 8 bytes) after 'ceiling'.
V1_FIELDS = FIELDS[:3] + ["(floor)"] + FIELDS[3:]

def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    buf = bytearray(open(sys.argv[1], "rb").read())
    ver, size, crc = struct.unpack_from("<IQI", buf, 16)
    if ver not in (1, 2):
        sys.exit(f"{sys.argv[1]}: format version {ver}, this script knows versions 1 and 2")
    order = V1_FIELDS if ver == 1 else FIELDS
    if zlib.crc32(bytes(buf[HEADER:HEADER + size])) != crc:
        sys.exit(f"{sys.argv[1]}: checksum mismatch")
    for kv in sys.argv[3:]:
        name, val = kv.split("=")
        if name not in FIELDS:
            sys.exit(f"unknown parameter {name}; valid: {', '.join(FIELDS)}")
        off = HEADER + 8 * order.index(name)
        old = struct.unpack_from("<d", buf, off)[0]
        struct.pack_into("<d", buf, off, float(val))
        print(f"{name}: {old} -> {float(val)}")
    struct.pack_into("<I", buf, 28, zlib.crc32(bytes(buf[HEADER:HEADER + size])))
    open(sys.argv[2], "wb").write(buf)

main()
