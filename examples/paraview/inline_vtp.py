"""Rewrite the .vtp files of a run folder written before tidesurf stored VTK data inline, so
that Debian's ParaView 5.11 can open them.

    python3 examples/paraview/inline_vtp.py RUN_DIR [RUN_DIR ...]

Older tidesurf builds wrote the arrays of each .vtp into one base64 <AppendedData> section at
the end. Debian bookworm's ParaView 5.11 (VTK 9.2) cannot read that section with bookworm's
expat 2.5.0-1+deb12u2 (its reparse-deferral fix for CVE-2023-52425): "Error parsing XML in
stream ... not well-formed (invalid token)"; Debian's VTK 9.1 reads it. Current builds
write each array inline (format="binary"). In a base64 appended section every array's bytes
are encoded separately, header and (compressed) blocks alike, exactly as an inline array's
text is, so an array's slice of the section, from its offset to the next one, is its inline
text: the rewrite moves the slices and touches no value. Plain Python, no VTK; files already
inline are left alone.
"""
import os
import re
import sys

_ARRAY = re.compile(r'<DataArray\b([^>]*?)format="appended"([^>]*?)offset="\s*(\d+)\s*"([^>]*?)/>')


def inline(text):
    """The file's text with every appended array inline; None if there is nothing to move."""
    start = text.find("<AppendedData")
    if start < 0:
        return None
    head = text[:start]
    opening = re.match(r'<AppendedData\s+encoding="base64"\s*>\s*_', text[start:])
    if not opening:
        raise ValueError("only a base64 <AppendedData> section can be moved inline (raw binary is not)")
    data_start = start + opening.end()
    data_end = text.index("</AppendedData>", data_start)
    data = text[data_start:data_end].rstrip()
    arrays = list(_ARRAY.finditer(head))
    offsets = sorted({int(m.group(3)) for m in arrays}) + [len(data)]
    out, pos = [], 0
    for m in arrays:
        begin = int(m.group(3))
        end = offsets[offsets.index(begin) + 1]
        attrs = (m.group(1) + 'format="binary"' + m.group(2) + m.group(4)).rstrip()
        out += [head[pos:m.start()], "<DataArray" + attrs + ">\n" + data[begin:end] + "\n</DataArray>"]
        pos = m.end()
    out.append(head[pos:].rstrip() + "\n")
    tail = text[data_end + len("</AppendedData>"):]
    return "".join(out) + tail.lstrip()


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    changed = 0
    for run_dir in sys.argv[1:]:
        if not os.path.isdir(run_dir):
            sys.exit("inline_vtp.py: not a folder: %s" % run_dir)
        for folder, dirs, files in os.walk(run_dir):
            dirs.sort()
            for name in sorted(files):
                if not name.endswith(".vtp"):
                    continue
                path = os.path.join(folder, name)
                with open(path, encoding="ascii") as f:
                    text = f.read()
                try:
                    new = inline(text)
                except ValueError as e:
                    sys.exit("inline_vtp.py: %s: %s" % (path, e))
                if new is None:
                    continue
                tmp = path + ".inline.tmp"
                with open(tmp, "w", encoding="ascii") as f:
                    f.write(new)
                os.replace(tmp, path)
                changed += 1
    print("inline_vtp.py: %d .vtp file(s) rewritten with inline data" % changed)


if __name__ == "__main__":
    main()
