#!/usr/bin/env python3
"""Code size, static instruction count, stack use and branch-freedom of each mapping on
Cortex-M, from the release build of the firmware demo (platforms/cortex-m), whose
`probe_*` functions are the library's mappings compiled on their own (not inlined).

usage: size_report.py   (run by platforms/size-report.sh; prints a markdown table)

- bytes: the symbol's size (llvm-nm), literal pool included;
- instructions: disassembled instructions (llvm-objdump), literal words and trailing
  alignment padding excluded;
- stack: bytes the prologue reserves (push / vpush / sub sp), plus the deepest callee's,
  read from the disassembly (the functions have no dynamic stack allocation);
- branch-free: no conditional branch (b<cond>, cbz, cbnz) in the body; on Thumb-2,
  predicated (IT-block) instructions do not branch and are counted separately;
- calls: other functions called (compiler-builtins routines such as soft-float).
"""
import glob
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TARGETS = ["thumbv6m-none-eabi", "thumbv7em-none-eabihf"]
OPT_LEVELS = ["3", "s"]
COND = "eq|ne|cs|hs|cc|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le"
COND_BRANCH = re.compile(rf"^(b({COND})(\.w|\.n)?|cbn?z)$")
LINE = re.compile(r"^\s*([0-9a-f]+):\s+(\S+)\s*(.*)$")
CALL = re.compile(r"<([^>+]+)>")


def tool(name):
    found = glob.glob(os.path.expanduser(
        f"~/.rustup/toolchains/*/lib/rustlib/*/bin/{name}"))
    if not found:
        sys.exit(f"{name} not found: rustup component add llvm-tools")
    return sorted(found)[0]


def build(target, opt):
    target_dir = os.path.join(HERE, "target", f"size-opt-{opt}")
    env = dict(os.environ, CARGO_TARGET_DIR=target_dir,
               CARGO_PROFILE_RELEASE_OPT_LEVEL=opt)
    subprocess.run(["cargo", "build", "--quiet", "--release", "--target", target],
                   cwd=os.path.join(HERE, "cortex-m"), env=env, check=True)
    return os.path.join(target_dir, target, "release", "trisample-cortex-m")


def symbols(elf):
    out = subprocess.run([tool("llvm-nm"), "-S", "--defined-only", elf],
                         capture_output=True, text=True, check=True).stdout
    sizes = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 4 and parts[2] in "tT":
            sizes[parts[3]] = (int(parts[0], 16) & ~1, int(parts[1], 16))
    return sizes


def disassemble(elf, name, extent):
    out = subprocess.run([tool("llvm-objdump"), "-d", "--no-show-raw-insn",
                          f"--disassemble-symbols={name}", elf],
                         capture_output=True, text=True, check=True).stdout
    lines = [m for m in map(LINE.match, out.splitlines()) if m]
    # Literal-pool words that the disassembler decodes as instructions: the addresses
    # that pc-relative loads read (`ldr rX, [pc, #n] @ 0xADDR`).
    data = set()
    for m in lines:
        if m.group(2).startswith("ldr") and "[pc" in m.group(3):
            ref = re.search(r"@ 0x([0-9a-f]+)", m.group(3))
            if ref:
                width = 8 if m.group(2).startswith("ldrd") else 4
                data.update(range(int(ref.group(1), 16), int(ref.group(1), 16) + width))
    insns = [(m.group(2), m.group(3)) for m in lines
             if not m.group(2).startswith(".") and int(m.group(1), 16) not in data
             # Alignment padding past the symbol's end is decoded too: drop it.
             and (extent is None or int(m.group(1), 16) < extent[0] + extent[1])]
    # Trailing alignment padding after the last return is never executed.
    while insns and (insns[-1][0] == "nop" or insns[-1] == ("mov", "r8, r8")):
        insns.pop()
    return insns


def reg_count(operands):
    regs = 0
    for part in operands.strip("{} ").split(","):
        part = part.strip()
        if "-" in part:
            lo, hi = (int(re.sub(r"\D", "", p)) for p in part.split("-"))
            regs += hi - lo + 1
        elif part:
            regs += 1
    return regs


def analyse(elf, name, sizes, seen=None):
    seen = seen or set()
    insns = disassemble(elf, name, sizes.get(name))
    stack = 0
    calls = set()
    cond = predicated = 0
    for mnemonic, operands in insns:
        base = mnemonic.split(".")[0]
        if base == "push":
            stack += 4 * reg_count(operands)
        elif base == "vpush":
            stack += 8 * reg_count(operands)
        elif base in ("sub", "subs") and operands.startswith("sp, ") and "#" in operands:
            stack += int(operands.rsplit("#", 1)[1], 0)
        if COND_BRANCH.match(mnemonic):
            cond += 1
        if base.startswith("it"):
            predicated += len(base) - 1
        if base in ("bl", "blx"):
            m = CALL.search(operands)
            calls.add(m.group(1) if m else operands)
    callee_stack = 0
    for callee in calls:
        if callee in sizes and callee not in seen:
            callee_stack = max(callee_stack,
                               analyse(elf, callee, sizes, seen | {name})["stack"])
    return {
        "bytes": sizes.get(name, (0, 0))[1],
        "instructions": len(insns),
        "stack": stack + callee_stack,
        "branch_free": cond == 0,
        "conditional_branches": cond,
        "predicated": predicated,
        "calls": sorted(calls),
    }


def main():
    rows = []
    for opt in OPT_LEVELS:
        for target in TARGETS:
            elf = build(target, opt)
            sizes = symbols(elf)
            for name in sorted(n for n in sizes if n.startswith("probe_")):
                rows.append((target, opt, name[len("probe_"):], analyse(elf, name, sizes)))
    print("| target | opt-level | function | bytes | instructions | stack (bytes) "
          "| branch-free | calls |")
    print("|---|---|---|---:|---:|---:|---|---|")
    for target, opt, name, r in rows:
        fn = name.replace("basu_owen_", "basu_owen::").replace(
            "square_root_", "square_root::").replace("low_distortion_", "low_distortion::")
        branch = "yes" if r["branch_free"] else f"no ({r['conditional_branches']} cond. branches)"
        if r["predicated"]:
            branch += f", {r['predicated']} predicated"
        calls = ", ".join(f"`{c}`" for c in r["calls"]) or "none"
        print(f"| {target} | {opt} | `{fn}` | {r['bytes']} | {r['instructions']} "
              f"| {r['stack']} | {branch} | {calls} |")


if __name__ == "__main__":
    main()
