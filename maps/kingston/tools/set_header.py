#!/usr/bin/env python3
"""Replace the date-stamped header comment of a SUMO output file with a fixed one.

Usage: tools/set_header.py IN OUT "comment text"

SUMO tools start their XML output with "<!-- generated on DATE by ... -->" (and the
configuration used, which may name temporary files).  To keep rebuilt files byte for
byte identical, the first comment, if it is such a header, is dropped and
"<!-- comment text -->" is written after the XML declaration.  OUT is written
atomically (temporary file + rename); IN and OUT may be the same file.
"""

import os
import sys


def main():
    src, dst, text = sys.argv[1], sys.argv[2], sys.argv[3]
    with open(src, encoding="utf-8") as f:
        data = f.read()
    decl = ""
    if data.startswith("<?xml"):
        end = data.index("?>") + 2
        decl, data = data[:end], data[end:]
    body = data.lstrip()
    if body.startswith("<!-- generated on") or body.startswith("<!--generated on"):
        body = body[body.index("-->") + 3:].lstrip()
    out = (decl + "\n" if decl else "") + "<!-- %s -->\n\n" % text.replace("--", "- -") + body
    tmp = dst + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(out)
    os.replace(tmp, dst)


if __name__ == "__main__":
    main()
