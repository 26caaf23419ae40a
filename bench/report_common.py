"""Shared by the benchmark reports: markdown tables and the generated blocks of
docs/benchmarks.md (text between a begin and an end marker, replaced whole on each run)."""
import os
import re


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return out


def marker(name):
    """The begin and end markers of the block `name`."""
    return ("<!-- %s:begin (generated: edit the script that writes it, not this block) -->" % name,
            "<!-- %s:end -->" % name)


def replace_block(md_path, name, lines):
    """Puts `lines` between the markers of block `name` in md_path (appending the block when the
    file lacks it), atomically."""
    begin, end = marker(name)
    body = "\n".join([begin, ""] + lines + ["", end])
    text = open(md_path).read() if os.path.exists(md_path) else "# Benchmarks\n"
    pattern = re.compile(re.escape(begin) + r".*?" + re.escape(end), re.S)
    if pattern.search(text):
        text = pattern.sub(lambda _: body, text)
    else:
        text = text.rstrip("\n") + "\n\n" + body + "\n"
    os.makedirs(os.path.dirname(os.path.abspath(md_path)), exist_ok=True)
    with open(md_path + ".tmp", "w") as f:
        f.write(text)
    os.replace(md_path + ".tmp", md_path)
