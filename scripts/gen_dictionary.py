#!/usr/bin/python3
"""Generate the dictionary outputs from dictionary/adcs.json (the single source of truth).

  /usr/bin/python3 scripts/gen_dictionary.py          # (re)write the generated files
  /usr/bin/python3 scripts/gen_dictionary.py --check  # exit 1 if any is stale (ctest dictionary.fresh)

Outputs (checked in):
  can_protocol/dictionary/dictionary_gen.hpp  flight tables (constexpr), hash, id constants
  ground/dictionary_text_gen.hpp              help texts and seed references for the ground tool
  docs/DICTIONARY.md                          human-readable reference

Dictionary hash: CRC-32 (ISO-HDLC, zlib.crc32) of the canonical JSON text, i.e.
json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True) encoded as ASCII.
Whitespace or key order changes do not change it; any content change does.
Standard library only.
"""
import json
import os
import sys
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = os.path.join(ROOT, "dictionary", "adcs.json")
OUT_FLIGHT = os.path.join(ROOT, "can_protocol", "dictionary", "dictionary_gen.hpp")
OUT_GROUND = os.path.join(ROOT, "ground", "dictionary_text_gen.hpp")
OUT_DOC = os.path.join(ROOT, "docs", "DICTIONARY.md")
NOTES = os.path.join(ROOT, "dictionary", "notes.md")  # hand-written prose appended to DICTIONARY.md

INT_LIMITS = {"u8": (0, 255), "u16": (0, 65535), "u32": (0, 4294967295),
              "i8": (-128, 127), "i16": (-32768, 32767), "i32": (-2147483648, 2147483647)}
TYPES = {"u8": "U8", "u16": "U16", "u32": "U32", "i8": "I8", "i16": "I16", "i32": "I32",
         "f32": "F32", "tle": "Tle", "key": "Key"}
BLOBS = ("tle", "key")  # fixed-size byte strings: no numeric range
AUTH = {"session": "Session", "open": "Open", "root": "Root"}


class DictError(Exception):
    pass


def canonical_hash(obj):
    text = json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return zlib.crc32(text.encode("ascii")) & 0xFFFFFFFF


def ident(name):
    """IDLE -> kIdle, uptime_s -> kUptimeS."""
    return "k" + "".join(p[:1].upper() + p[1:].lower() for p in name.replace("-", "_").split("_") if p)


def cstr(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def check_range(what, t, lo, hi):
    if t not in TYPES:
        raise DictError(f"{what}: unknown type {t}")
    if t in BLOBS:
        return
    if lo > hi:
        raise DictError(f"{what}: min {lo} > max {hi}")
    if t in INT_LIMITS:
        a, b = INT_LIMITS[t]
        if not (isinstance(lo, int) and isinstance(hi, int)) or lo < a or hi > b:
            raise DictError(f"{what}: range [{lo}, {hi}] does not fit {t}")


def range_init(t, lo, hi):
    if t == "f32":
        return f"{{ValueType::F32, 0, 0, {float(lo)!r}F, {float(hi)!r}F}}"
    if t in BLOBS:
        return f"{{ValueType::{TYPES[t]}, 0, 0, 0.0F, 0.0F}}"
    return f"{{ValueType::{TYPES[t]}, {lo}LL, {hi}LL, 0.0F, 0.0F}}"


def validate(d):
    nodes = {n["name"]: n for n in d["nodes"]}
    states = d["states"]["list"]
    if len(states) > 8:
        raise DictError("at most 8 states (bit mask)")
    if d["states"]["initial"] not in states:
        raise DictError("initial state not in the list")
    for kind in ("commands", "parameters", "telemetry", "buffers"):
        ids = [e["id"] for e in d[kind]]
        names = [e["name"] for e in d[kind]]
        if len(set(ids)) != len(ids) or len(set(names)) != len(names):
            raise DictError(f"{kind}: duplicate id or name")
        if any(not 0 <= i <= 255 for i in ids):
            raise DictError(f"{kind}: ids are one byte")
    pnames = {p["name"] for p in d["parameters"]}
    tnames = {t["name"] for t in d["telemetry"]}
    for c in d["commands"]:
        for n in c["nodes"]:
            if n not in nodes or not nodes[n]["board"]:
                raise DictError(f"command {c['name']}: unknown board {n}")
        for s in c["states"] + ([c["goto"]] if "goto" in c else []):
            if s not in states:
                raise DictError(f"command {c['name']}: unknown state {s}")
        if len(c["args"]) > 6:
            raise DictError(f"command {c['name']}: at most 6 arguments")
        if c.get("auth", "session") not in AUTH:
            raise DictError(f"command {c['name']}: auth must be one of {sorted(AUTH)}")
        for a in c["args"]:
            check_range(f"{c['name']}.{a['name']}", a["type"], a.get("min", 0), a.get("max", 0))
        if "sets" in c and c["sets"] not in pnames:
            raise DictError(f"command {c['name']}: sets unknown parameter")
        size = 1 + sum(wire_sizes(a["type"]) for a in c["args"])
        if size > 256:
            raise DictError(f"command {c['name']}: {size} bytes exceed the CSP MTU")
    for p in d["parameters"]:
        check_range(p["name"], p["type"], p["min"], p["max"])
        if not p["min"] <= p["default"] <= p["max"]:
            raise DictError(f"parameter {p['name']}: default outside its range")
    for b in d["buffers"]:
        for col in b["columns"]:
            if col not in tnames:
                raise DictError(f"buffer {b['name']}: unknown column {col}")


def wire_sizes(t):
    return {"u8": 1, "i8": 1, "u16": 2, "i16": 2, "u32": 4, "i32": 4, "f32": 4, "tle": 138, "key": 32}[t]


def node_mask(d, names):
    boards = [n["name"] for n in d["nodes"] if n["board"]]
    m = 0
    for n in names:
        m |= 1 << boards.index(n)
    return m


def state_mask(d, names):
    states = d["states"]["list"]
    m = 0
    for s in names:
        m |= 1 << states.index(s)
    return m


def gen_flight(d, h):
    o = []
    w = o.append
    w("// GENERATED by scripts/gen_dictionary.py from dictionary/adcs.json - do not edit.")
    w("// Flight tables of the dictionary (docs/DICTIONARY.md). Regenerate after editing the JSON:")
    w("//   /usr/bin/python3 scripts/gen_dictionary.py")
    w("#pragma once")
    w("#include <cstddef>")
    w("#include <cstdint>")
    w("")
    w('#include "can_protocol/dictionary/types.hpp"')
    w("")
    w("namespace adcs::dict {")
    w("")
    w("/// CRC-32 (zlib) of the canonical JSON of dictionary/adcs.json; CMP ident reports it.")
    w(f"inline constexpr std::uint32_t kDictionaryHash = 0x{h:08X}u;")
    w("")
    for k, v in d["ports"].items():
        w(f"inline constexpr std::uint8_t {ident(k + '_port')} = {v};")
    w("")
    w("namespace node {")
    bi = 0
    nodes = []
    for n in d["nodes"]:
        mask = (1 << bi) if n["board"] else 0
        bi += 1 if n["board"] else 0
        nodes.append((n, mask))
        w(f"inline constexpr std::uint16_t {ident(n['name'])}Address = {n['address']};")
        if mask:
            w(f"inline constexpr std::uint8_t {ident(n['name'])}Mask = 0x{mask:02X};")
    w("}  // namespace node")
    w("inline constexpr NodeSpec kNodes[] = {")
    for n, mask in nodes:
        w(f"    {{{cstr(n['name'])}, {n['address']}, 0x{mask:02X}}},")
    w("};")
    w("")
    states = d["states"]["list"]
    w("namespace state {")
    for i, s in enumerate(states):
        w(f"inline constexpr std::uint8_t {ident(s)} = {i};")
    w("}  // namespace state")
    w(f"inline constexpr std::size_t kNumStates = {len(states)};")
    w("inline constexpr const char* kStateNames[kNumStates] = {" + ", ".join(cstr(s) for s in states) + "};")
    w(f"inline constexpr std::uint8_t kInitialState = {states.index(d['states']['initial'])};")
    w("")
    w("namespace cmd {")
    for c in d["commands"]:
        w(f"inline constexpr std::uint8_t {ident(c['name'])} = {c['id']};")
    w("}  // namespace cmd")
    w("namespace param {")
    for p in d["parameters"]:
        w(f"inline constexpr std::uint8_t {ident(p['name'])} = {p['id']};")
    w("}  // namespace param")
    w("namespace tlm {")
    for t in d["telemetry"]:
        w(f"inline constexpr std::uint8_t {ident(t['name'])} = {t['id']};")
    w("}  // namespace tlm")
    w("namespace buffer {")
    for b in d["buffers"]:
        w(f"inline constexpr std::uint8_t {ident(b['name'])} = {b['id']};")
    w("}  // namespace buffer")
    w("")
    pid = {p["name"]: p["id"] for p in d["parameters"]}
    args, replies, cmds = [], [], []
    for c in d["commands"]:
        fa, fr = len(args), len(replies)
        for a in c["args"]:
            args.append(f"    {{{cstr(a['name'])}, {range_init(a['type'], a.get('min', 0), a.get('max', 0))}, {cstr(a.get('unit', '-'))}}},")
        for i, r in enumerate(c.get("reply", [])):
            replies.append(f"    {{{cstr(r['name'])}, {i}, ValueType::{TYPES[r['type']]}, {cstr(r.get('unit', '-'))}}},")
        goto = states.index(c["goto"]) if "goto" in c else -1
        sets = pid[c["sets"]] if "sets" in c else -1
        cmds.append(f"    {{{cstr(c['name'])}, {c['id']}, 0x{node_mask(d, c['nodes']):02X}, 0x{state_mask(d, c['states']):02X}, "
                    f"{goto}, {fa}, {len(c['args'])}, {fr}, {len(c.get('reply', []))}, {sets}, "
                    f"Auth::{AUTH[c.get('auth', 'session')]}}},")
    w("inline constexpr ArgSpec kArgs[] = {")
    o.extend(args or ['    {"", {}, ""},'])
    w("};")
    w("inline constexpr FieldSpec kReplyFields[] = {")
    o.extend(replies or ['    {"", 0, ValueType::U8, ""},'])
    w("};")
    w("inline constexpr CommandSpec kCommands[] = {")
    o.extend(cmds)
    w("};")
    w("")
    w("inline constexpr ParamSpec kParams[] = {")
    for p in d["parameters"]:
        isf = p["type"] == "f32"
        idef = 0 if isf else p["default"]
        fdef = float(p["default"]) if isf else 0.0
        w(f"    {{{cstr(p['name'])}, {p['id']}, {range_init(p['type'], p['min'], p['max'])}, "
          f"0x{node_mask(d, p['nodes']):02X}, {'true' if p['writable'] else 'false'}, {idef}LL, {fdef!r}F, {cstr(p['unit'])}}},")
    w("};")
    w("")
    w("/// Telemetry frame (port kTelemetryPort): these fields in this order, big-endian.")
    w("inline constexpr FieldSpec kTelemetry[] = {")
    for t in d["telemetry"]:
        w(f"    {{{cstr(t['name'])}, {t['id']}, ValueType::{TYPES[t['type']]}, {cstr(t['unit'])}}},")
    w("};")
    tindex = {t["name"]: i for i, t in enumerate(d["telemetry"])}
    cols, bufs = [], []
    for b in d["buffers"]:
        bufs.append(f"    {{{cstr(b['name'])}, {b['id']}, {b['rows']}, {len(cols)}, {len(b['columns'])}}},")
        cols.extend(tindex[c] for c in b["columns"])
    w("inline constexpr std::uint8_t kBufferColumns[] = {" + ", ".join(str(c) for c in cols) + "};")
    w("inline constexpr BufferSpec kBuffers[] = {")
    o.extend(bufs)
    w("};")
    w("")
    w("}  // namespace adcs::dict")
    return "\n".join(o) + "\n"


def gen_ground(d, h):
    o = []
    w = o.append
    w("// GENERATED by scripts/gen_dictionary.py from dictionary/adcs.json - do not edit.")
    w("// Ground-only texts, indexed like the tables of can_protocol/dictionary/dictionary_gen.hpp.")
    w("#pragma once")
    w("")
    w("namespace adcs::ground::text {")
    w("")
    for kind, key in (("commands", "kCommandHelp"), ("parameters", "kParamHelp"),
                      ("telemetry", "kTelemetryHelp"), ("buffers", "kBufferHelp"), ("nodes", "kNodeHelp")):
        w(f"inline constexpr const char* {key}[] = {{")
        for e in d[kind]:
            w(f"    {cstr(e.get('help', ''))},")
        w("};")
    w("inline constexpr const char* kCommandSeed[] = {")
    for c in d["commands"]:
        w(f"    {cstr(c.get('seed', ''))},")
    w("};")
    w("")
    w("}  // namespace adcs::ground::text")
    return "\n".join(o) + "\n"


def fmt_range(t, lo, hi):
    if t == "tle":
        return "138 bytes (2 x 69 chars, checksums)"
    if t == "key":
        return "32 bytes"
    return f"{lo} .. {hi}"


def gen_doc(d, h):
    o = []
    w = o.append
    states = d["states"]["list"]
    w("# Dictionary: telecommands, parameters, telemetry")
    w("")
    w("<!-- GENERATED by scripts/gen_dictionary.py from dictionary/adcs.json - do not edit. -->")
    w("")
    w("Source of truth: [`dictionary/adcs.json`](../dictionary/adcs.json). The generator")
    w("`scripts/gen_dictionary.py` writes the flight tables `can_protocol/dictionary/dictionary_gen.hpp`")
    w("(decoded by `can_protocol/dictionary/decoder.hpp`), the ground texts `ground/dictionary_text_gen.hpp`")
    w("and this page; ctest `dictionary.fresh` fails when any of them is stale.")
    w("")
    w(f"**Dictionary hash: `0x{h:08X}`** - CRC-32 (zlib) of the canonical JSON")
    w("(`json.dumps(sort_keys=True, separators=(',', ':'))`). Nodes report it in CMP ident")
    w("(code 0x41, last 4 bytes); `./adcs ground ident` warns when it differs from the tool's.")
    w("")
    w("Contents: every telecommand of seed 001 Table H.1 (ADCS_ON/OFF/SET_DEFAULT go to the EPS),")
    w("the Table H.2 parameters, the housekeeping telemetry and the buffers. The flight dispatcher")
    w("(`modes/tc_dispatch.hpp`) decodes, authenticates and state-checks every request against")
    w("these tables; the rules it adds are in the notes after the tables.")
    w("")
    w("## Ports and wire formats (all integers big-endian, f32 as IEEE-754 bits)")
    w("")
    w("| port | service | request | reply |")
    w("|---|---|---|---|")
    p = d["ports"]
    w(f"| {p['telecommand']} | telecommand | `[cmd id][args...][auth trailer]` (no trailer if auth = open) | `[cmd id][reason][detail][reply fields...]` if reason = 0, else `[cmd id][reason][detail][reason text]` |")
    w(f"| {p['parameter']} | parameter | get `[1][param id]`, set `[2][param id][value][auth trailer]` | `[op][param id][reason][value]` (current value) if reason = 0, else `[op][param id][reason][reason text]` |")
    w(f"| {p['telemetry']} | telemetry | `[1]` | `[1][telemetry fields in table order]` |")
    w(f"| {p['dump']} | buffer dump | `[buffer id][first row u16]` | `[buffer id][reason][first row u16][rows stored u16][n u8][n rows]` |")
    w("")
    w("Reasons: 0 ok, 1 unknown command, 2 wrong node, 3 bad length, 4 out of range, 5 not accepted")
    w("in the current state, 6 bad format (TLE checksum/characters), 7 unknown parameter, 8 read-only,")
    w("9 bad request, 10 unknown buffer, 11 not authenticated (detail = modes::AuthResult), 12 refused")
    w("by a guard (detail = modes::Reject: rate above threshold, rate unknown, actuators prohibited,")
    w("busy, ...), 13 failed on board (storage write, TLE parse). `detail` is the argument index for")
    w("4 and 6. The reason text (ASCII, at most 96 bytes) names the state or the allowed range, e.g.")
    w("`state IDLE; accepted in: DETUMBLE` or `duration = 7000 outside [0, 6000] s`.")
    w("Standard CSP services (ping 1, ps 2, memfree 3, reboot 4, buf_free 5, uptime 6, CMP ident 0)")
    w("are described in [CSP.md](CSP.md); on the ADCS nodes reboot/shutdown also need the trailer.")
    w("")
    w("## Nodes")
    w("")
    w("| name | CSP address | description |")
    w("|---|---|---|")
    for n in d["nodes"]:
        w(f"| {n['name']} | {n['address']} | {n.get('help', '')} |")
    w("")
    w(f"## States\n\n{', '.join(f'{i} {s}' for i, s in enumerate(states))}; initial: {d['states']['initial']}. {d['states'].get('help', '')}")
    w("")
    w("## Telecommands")
    w("")
    w("| id | name | nodes | accepted in | auth | arguments | effect | seed |")
    w("|---|---|---|---|---|---|---|---|")
    for c in d["commands"]:
        args = "<br>".join(f"`{a['name']}` {a['type']} {fmt_range(a['type'], a.get('min'), a.get('max'))} [{a.get('unit', '-')}]" for a in c["args"]) or "-"
        eff = c["help"]
        if "goto" in c:
            eff += f" -> {c['goto']}"
        if c.get("reply"):
            eff += " Reply: " + ", ".join(f"`{r['name']}` {r['type']}" for r in c["reply"]) + "."
        w(f"| {c['id']} | {c['name']} | {', '.join(c['nodes'])} | {', '.join(c['states']) or 'any (no ADCS state)'} | {c.get('auth', 'session')} | {args} | {eff} | {c.get('seed', '-')} |")
    w("")
    w("## Parameters")
    w("")
    w("| id | name | type | default | range | unit | access | description |")
    w("|---|---|---|---|---|---|---|---|")
    for q in d["parameters"]:
        w(f"| {q['id']} | {q['name']} | {q['type']} | {q['default']} | {q['min']} .. {q['max']} | {q['unit']} | "
          f"{'rw' if q['writable'] else 'ro'} | {q['help']} {('(' + q['seed'] + ')') if 'seed' in q else ''} |")
    w("")
    w("## Telemetry (one frame, in this order)")
    w("")
    w("| id | name | type | unit | description |")
    w("|---|---|---|---|---|")
    for t in d["telemetry"]:
        w(f"| {t['id']} | {t['name']} | {t['type']} | {t['unit']} | {t['help']} |")
    w("")
    w("## Buffers")
    w("")
    w("| id | name | rows | columns | description |")
    w("|---|---|---|---|---|")
    for b in d["buffers"]:
        w(f"| {b['id']} | {b['name']} | {b['rows']} | {', '.join(b['columns'])} | {b['help']} |")
    if os.path.exists(NOTES):
        w("")
        o.append(open(NOTES, encoding="utf-8").read().rstrip("\n"))
    return "\n".join(o) + "\n"


def main(argv):
    check = "--check" in argv
    with open(SRC, encoding="utf-8") as f:
        d = json.load(f)
    try:
        validate(d)
    except DictError as e:
        print(f"gen_dictionary: {SRC}: {e}", file=sys.stderr)
        return 2
    h = canonical_hash(d)
    outs = {OUT_FLIGHT: gen_flight(d, h), OUT_GROUND: gen_ground(d, h), OUT_DOC: gen_doc(d, h)}
    stale = []
    for path, text in outs.items():
        old = open(path, encoding="utf-8").read() if os.path.exists(path) else None
        if old != text:
            stale.append(os.path.relpath(path, ROOT))
            if not check:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(text)
    if check:
        if stale:
            print("gen_dictionary: stale (run /usr/bin/python3 scripts/gen_dictionary.py): " + ", ".join(stale), file=sys.stderr)
            return 1
        print(f"gen_dictionary: up to date, hash 0x{h:08X}")
        return 0
    print(f"gen_dictionary: hash 0x{h:08X}; wrote {', '.join(stale) if stale else 'nothing (up to date)'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
