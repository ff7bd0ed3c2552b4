"""Writes the ```cpp blocks of a Markdown page, in order, to one C++ source file."""
import re
import sys

page, out = sys.argv[1], sys.argv[2]
text = open(page, encoding="utf-8").read()
blocks = re.findall(r"^```cpp\n(.*?)^```", text, flags=re.S | re.M)
if not blocks:
    sys.exit(f"{page}: no cpp blocks")
with open(out, "w", encoding="utf-8") as f:
    f.write(f"// Generated from {page} by tests/guide/extract_code.py: edit the page, not this file.\n")
    f.write("\n".join(blocks))
