#!/usr/bin/env python3
"""Worst stack depth along the call chains of the given roots, from GCC's call-graph files.

    stack_depth.py BOUND ROOT_PREFIX[,ROOT_PREFIX...] FILE.ci...

The .ci files come from -fcallgraph-info=su: one node per function with its frame size (the
.su figure: "N bytes (static)", "(dynamic)" or "(dynamic,bounded)"), one edge per call site.
For every function whose demangled name starts with a ROOT_PREFIX ("topogrid::status
topogrid::extract_skeleton"), the deepest chain is the frame plus the deepest callee chain.
Fails (exit 1) when a chain exceeds BOUND bytes, a frame is not static, the graph has a cycle
(recursion, forbidden in the core), or a call goes to a function that is neither defined in
the files nor a known runtime routine.

An indirect call is a step's dispatch (core/skeleton/internal/topogrid/detail/variants.h: a
table of the variants of one step, each in its own file of the step's folder). It is counted as
a call to every variant it can reach: every function defined in the caller's folder that no
function calls directly and that makes no indirect call itself (the table's entries). An
indirect call elsewhere, or in a folder without such functions, is unknown depth: a failure.
"""
import os
import re
import sys

# Compiler-generated calls into the C library / libgcc, with a budget each (newlib's and
# libgcc's ARM versions are leaf functions using at most a few registers' worth of stack).
RUNTIME = {"memset": 16, "memcpy": 16, "memmove": 16, "__aeabi_memset": 16, "__aeabi_memcpy": 16,
           "__aeabi_memclr": 16, "__aeabi_memclr4": 16, "__aeabi_memcpy4": 16, "__aeabi_memset4": 16,
           "__aeabi_uldivmod": 32, "__aeabi_ldivmod": 32, "__aeabi_uidivmod": 8, "__aeabi_idivmod": 8,
           "__aeabi_uidiv": 8, "__aeabi_idiv": 8, "__aeabi_lmul": 8}

NODE = re.compile(r'node: \{ title: "([^"]*)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
FRAME = re.compile(r"\\n(\d+) bytes \(([a-z,]+)\)")


def symbol(title):
    return title.rsplit(":", 1)[-1]


def is_local(sym):
    """Whether a mangled name has internal linkage (anonymous namespace or static, as each
    variant file's copy of a shared helper), so that such functions of one name in two files
    are two functions."""
    if "_GLOBAL__N" in sym or sym.startswith("_ZL"):
        return True
    i = 3 if sym.startswith("_ZN") else len(sym)
    while i < len(sym):  # the nested names: <length><name>..., an L before a local one
        if sym[i] == "L":
            return True
        m = re.match(r"\d+", sym[i:])
        if not m:
            return False
        i += len(m.group(0)) + int(m.group(0))
    return False


def key_of(title):
    return title if is_local(symbol(title)) else symbol(title)


def main():
    bound = int(sys.argv[1])
    roots = sys.argv[2].split(",")
    frames, names, calls, folders = {}, {}, {}, {}
    for path in sys.argv[3:]:
        text = open(path).read()
        for title, label in NODE.findall(text):
            m = FRAME.search(label)
            if not m:
                continue  # a declaration: the definition is in another file
            key = key_of(title)
            frames[key] = (int(m.group(1)), m.group(2))
            names[key] = label.split("\\n")[0]
            folders[key] = os.path.dirname(title.rsplit(":", 1)[0])
        for src, dst in EDGE.findall(text):
            calls.setdefault(key_of(src), set()).add(key_of(dst))

    called = {d for targets in calls.values() for d in targets}
    dispatchers = {s for s, targets in calls.items() if "__indirect_call" in targets}
    for fn in dispatchers:
        variants = {k for k in frames if folders[k] == folders.get(fn) and k not in called
                    and k not in dispatchers}
        if variants:
            calls[fn] = (calls[fn] - {"__indirect_call"}) | variants

    problems = []
    for key, (size, kind) in frames.items():
        if kind != "static":
            problems.append(f"{names[key]}: frame is {kind} ({size} bytes)")
    depth, path, state = {}, {}, {}

    def visit(root):  # iterative depth-first search: the checker obeys the rule it checks
        stack = [(root, iter(sorted(calls.get(root, ()))))]
        state[root] = "open"
        while stack:
            fn, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                stack.pop()
                best, via = 0, None
                for c in calls.get(fn, ()):
                    if depth.get(c, 0) > best:
                        best, via = depth[c], c
                depth[fn] = frames[fn][0] + best
                path[fn] = via
                state[fn] = "done"
                continue
            if nxt in RUNTIME:
                depth[nxt], path[nxt], state[nxt] = RUNTIME[nxt], None, "done"
                names.setdefault(nxt, nxt)
                continue
            if nxt not in frames:
                problems.append(f"{names[fn]}: calls {nxt}, whose stack use is unknown")
                depth[nxt], path[nxt], state[nxt] = 0, None, "done"
                names.setdefault(nxt, nxt)
                continue
            if state.get(nxt) == "open":
                problems.append(f"recursion: {names[fn]} -> {names[nxt]}")
                continue
            if state.get(nxt) != "done":
                state[nxt] = "open"
                stack.append((nxt, iter(sorted(calls.get(nxt, ())))))

    checked = [k for k in frames if any(names[k].startswith(r) for r in roots)]
    if not checked:
        problems.append(f"no function matches {roots}")
    worst = 0
    for root in sorted(checked, key=lambda k: names[k]):
        visit(root)
        worst = max(worst, depth[root])
        chain, k = [], root
        while k is not None:
            chain.append(f"{names[k].split('(')[0].split(' ')[-1]} {frames[k][0] if k in frames else RUNTIME.get(k, 0)}")
            k = path.get(k)
        print(f"{depth[root]:5d} bytes  {names[root]}")
        print(f"             {' -> '.join(chain)}")
        if depth[root] > bound:
            problems.append(f"{names[root]}: {depth[root]} bytes > bound {bound}")
    for p in problems:
        print("FAIL:", p)
    print(f"worst chain {worst} bytes, bound {bound}: {'FAILED' if problems else 'ok'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
