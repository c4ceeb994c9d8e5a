#!/usr/bin/env bash
# Writes the seed corpora of the fuzz targets (fuzz/corpus/<target>/seed-*) from the real
# files of the tree: the model descriptions, the shipped SSD and SSVs (with their namespace
# prefixes, without them and with others), a DEM force table, a study.toml, the LIGGGHTS
# output fixtures, FMU archives (our FMUs without their large libraries, the test FMU
# stair with its library), ELF/PE files and FMI 3.0 call sequences (a normal run, logging
# and refused calls, the other types, instantiation variants, FMU states) in the byte
# format of fuzz/src/sequence3.rs. Idempotent; the fuzzers add their own inputs beside
# these. Usage: scripts/fuzz_seeds.sh (after scripts/package.sh)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
C=fuzz/corpus
mkdir -p $C/{model_description,ssd,ssv,force_table,study_toml,dem_parse,fmu_archive,binary_check,fmi_boom,fmi_pipeline_force,fmi3_boom,fmi3_pipeline_force,fmi_boom_sections,fmi3_boom_sections}

cp modelDescription/Boom.xml $C/model_description/seed-Boom.xml
cp modelDescription/PipelineForce.xml $C/model_description/seed-PipelineForce.xml
cp cosim/tests/fixtures/stair/modelDescription.xml $C/model_description/seed-stair.xml
# aliases: an FMI 2.0 alias set of an output, a local and a calculatedParameter (gain2), FMI
# 3.0 <Alias> elements (gain3, everything); a negated alias, an alias clash, a lost alias
F3=cosim/tests/fixtures/fmi3
cp $F3/gain2.xml $C/model_description/seed-aliases-gain2.xml
sed -e 's/name="y1_copy" valueReference="21"/name="y1_copy" valueReference="21" alias="negatedAlias"/' \
  $F3/gain2.xml > $C/model_description/seed-negated-alias.xml
mkdir -p $C/model_description_3
cp $F3/everything.xml $C/model_description_3/seed-everything.xml
cp $F3/gain3.xml $C/model_description_3/seed-aliases-gain3.xml
cp cosim/tests/fixtures/stair3/modelDescription.xml $C/model_description_3/seed-stair3.xml
sed -e 's/<Alias name="out_f64"/<Alias name="y_f32"/; s/<Alias name="out_i32"/<Alias name="out_str"/' \
  $F3/everything.xml > $C/model_description_3/seed-alias-clash.xml
sed -e 's|  </ModelVariables>|    <Alias name="lost"/>\n  </ModelVariables>|' \
  $F3/everything.xml > $C/model_description_3/seed-lost-alias.xml

SSD=systems/boom-pumping/SystemStructure.ssd
cp $SSD $C/ssd/seed-prefixed.ssd
sed -e 's/ssd://g; s/ssv://g; s/ssc://g; s/osp://g; s/xmlns:ssd=/xmlns=/' $SSD > $C/ssd/seed-plain.ssd
sed -e 's/ssd:/x:/g; s/xmlns:ssd=/xmlns:x=/' $SSD > $C/ssd/seed-other-prefix.ssd

for f in systems/boom-pumping/resources/*.ssv; do
  b=$(basename "$f" .ssv)
  cp "$f" "$C/ssv/seed-$b.ssv"
  { printf 'prefix=boom.\n'; cat "$f"; } > "$C/ssv/seed-$b-prefix-boom.ssv"
  { printf 'prefix=pf.\n'; sed -e 's/ssv://g' "$f"; } > "$C/ssv/seed-$b-plain-prefix-pf.ssv"
done

# a DEM section table (boomsim dem pipe, the smoke run of the tests), else one written here
if [ -f target/dem-smoke/pipe/force_table.csv ]; then
  head -c 6000 target/dem-smoke/pipe/force_table.csv | sed '$d' > $C/force_table/seed-dem-smoke.csv
fi
printf '# force_model = 0\n# table_periodic = true\nrun,time,F2,F3,F4,F5,F6,F7\n1,0,1,2,3,4,5,6\n1,0.5,2,3,4,5,6,7\n2,0,1.5,2,3,4,5,6\n2,0.5,2,3.5,4,5,6,7\n' > $C/force_table/seed-two-runs.csv

cat > $C/study_toml/seed-study.toml <<'TOML'
samples = 200
seed = 1
stop_time = 30.0
step = 0.01
jobs = 2
params = ["pf.corr_time=1.5", "boom.corr_time=1.5"]
param_sets = ["paper-literal"]
param_intervals = ["boom.k=0.9..1.1", "pf.density_lower=0.95..1.05"]
lhs = 4
keep_samples = false
branch_at = 10.0
sweep = "pf.stroke_period=1.5..8:40"
force_table = "results/dem/pipe-default/force_table.csv"
TOML

F=dem/tests/fixtures/dem
for f in pipe_stdout slump_stdout error_stdout bigdt_stdout; do
  { printf '\0'; cat $F/$f.txt; } > $C/dem_parse/seed-$f
done
for f in slump_initial slump_final; do { printf '\1'; cat $F/$f.dump; } > $C/dem_parse/seed-$f; done
{ printf '\2'; head -c 8000 $F/pipe_forces.txt | sed '$d'; } > $C/dem_parse/seed-pipe_forces

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cc -shared -fPIC -O2 -s -o "$tmp/stair.so" cosim/tests/fixtures/stair/stair.c
cp "$tmp/stair.so" $C/binary_check/seed-stair.so
python3 - "$tmp" "$C" <<'PY'
import os, struct, sys, zipfile
tmp, corpus = sys.argv[1], sys.argv[2]
def pack(dst, entries):
    with zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in entries:
            z.writestr(name, data)
stair_md = open("cosim/tests/fixtures/stair/modelDescription.xml", "rb").read()
pack(f"{corpus}/fmu_archive/seed-stair.fmu",
     [("modelDescription.xml", stair_md), ("binaries/linux64/stair.so", open(f"{tmp}/stair.so", "rb").read())])
for fmu in ("Boom", "PipelineForce"):
    src = f"target/fmu/{fmu}.fmu"
    if os.path.exists(src):
        with zipfile.ZipFile(src) as z:
            kept = [(n, z.read(n)) for n in z.namelist() if not n.startswith("binaries/")]
        pack(f"{corpus}/fmu_archive/seed-{fmu}-without-binary.fmu", kept)
pack(f"{corpus}/fmu_archive/seed-unsafe-name.fmu", [("../evil.txt", b"x"), ("modelDescription.xml", stair_md)])
# a minimal PE32+ DLL with one section (the layout the binary_check tests use)
f = bytearray(0x400)
f[0:2] = b"MZ"; f[0x3c:0x40] = struct.pack("<I", 0x80); f[0x80:0x84] = b"PE\0\0"
coff = 0x84
f[coff:coff+4] = struct.pack("<HH", 0x8664, 1)
f[coff+16:coff+20] = struct.pack("<HH", 240, 0x2022)
opt = coff + 20
f[opt:opt+2] = struct.pack("<H", 0x20b); f[opt+60:opt+64] = struct.pack("<I", 0x200)
sec = opt + 240
f[sec:sec+5] = b".text"; f[sec+16:sec+24] = struct.pack("<II", 0x200, 0x200)
open(f"{corpus}/binary_check/seed-minimal.dll", "wb").write(bytes(f))
PY
# FMI 3.0 call sequences, one tag byte per call and its arguments (Op3::read in
# fuzz/src/sequence3.rs); a variable is picked by its index among those of its type
python3 - "$C" <<'PY'
import struct, sys
import xml.etree.ElementTree as ET
corpus = sys.argv[1]
# SPECIAL_REALS indices
ZERO, ONE, H, TENTH, SIXTY, NAN, INF, DEG90, KILO = 0, 2, 6, 7, 9, 17, 18, 20, 22
def real(i): return bytes([i])
def raw_real(x): return b"\xf0" + struct.pack("<d", x)
def op(tag, *args): return bytes([tag]) + b"".join(args)
def picks(*p): return bytes([len(p)]) + b"".join(p)
RIGHT = b"\x00"  # nValues: the right one
def values(*v): return bytes([len(v) - 1]) + b"".join(v)
def instantiate(flags, name=0, token=0, resource=0): return op(0, bytes([flags, name, token, resource]))
RIGHT_TOKEN, EVENT_MODE, LOGGING_ON, LOGGER = 1, 2, 4, 8
def free_instance(mode): return op(1, bytes([mode]))
def debug_logging(on, *cats): return op(2, bytes([on, len(cats)]), bytes(cats))
def enter_init(flags, tol, start, stop): return op(3, bytes([flags]), tol, start, stop)
EXIT_INIT, TERMINATE, RESET = op(4), op(5), op(6)
def get(tag, p, nv=RIGHT): return op(tag, p, nv)
GET_F64, GET_I32, GET_BOOL, GET_STR = 7, 8, 9, 10
def set_(tag, p, nv, v): return op(tag, p, nv, v)
SET_F64, SET_I32, SET_BOOL, SET_STR = 11, 12, 13, 14
def other(get, which, p, nv=RIGHT, fill=0):
    return op(15, bytes([which]), p, nv) if get else op(16, bytes([which]), p, nv, bytes([fill]))
def null_arrays(which, n): return op(17, bytes([which, n]))
def step(h=real(H), start=None):
    return op(18, b"\x00" if start is None else b"\x01" + start, h, b"\x00")
def get_state(i): return op(19, bytes([i]))
def set_state(i): return op(20, bytes([i]))
def free_state(i): return op(21, bytes([i]))
def unsupported(which, pick=b"\x00"): return op(22, bytes([which]), pick)
VERSION = op(23)

for fmu, target in (("Boom", "fmi3_boom"), ("PipelineForce", "fmi3_pipeline_force")):
    root = ET.parse(f"modelDescription/fmi3/{fmu}.xml").getroot()
    by_type = {}
    for v in root.find("ModelVariables"):
        by_type.setdefault(v.tag, []).append(v.attrib)
    def known(ty, name):
        i = [v["name"] for v in by_type[ty]].index(name)
        assert i < 0xE0
        return bytes([i])
    def of(ty, causality):
        return [known(ty, v["name"]) for v in by_type.get(ty, []) if v.get("causality") == causality]
    inputs, outputs = of("Float64", "input"), of("Float64", "output")
    time = known("Float64", "time")
    normal = b"".join([
        enter_init(2, real(ZERO), real(ZERO), real(SIXTY)),
        set_(SET_F64, picks(*inputs[:2]), RIGHT, values(real(KILO) if fmu == "Boom" else real(DEG90))),
        EXIT_INIT,
        step(), step(), step(),
        get(GET_F64, picks(time, *outputs[:4])),
        get(GET_BOOL, picks(*of("Boolean", "output"))) if fmu == "Boom" else b"",
        get_state(0), step(), set_state(0), step(),
        get(GET_F64, picks(time)),
        free_state(0), free_state(0),
        TERMINATE,
        get(GET_F64, picks(time, *outputs)),
        free_instance(1),
    ])
    logging = b"".join([
        instantiate(RIGHT_TOKEN | LOGGING_ON | LOGGER),
        debug_logging(1, 2),
        step(), get(GET_F64, picks(time)), EXIT_INIT, TERMINATE,
        enter_init(0, real(ZERO), real(ZERO), real(ZERO)),
        EXIT_INIT,
        *[unsupported(i) for i in range(37)],
        unsupported(146), unsupported(147), VERSION,  # with loggingOn: 146 % 37 = 35
        step(real(NAN)), step(real(ZERO)), step(real(ONE), real(INF)),
        TERMINATE, step(), RESET, get(GET_F64, picks(time)),
    ])
    params_f = of("Float64", "parameter")
    params_i = of("Int32", "parameter")
    params_b = of("Boolean", "parameter")
    strings = of("String", "parameter")
    types = b"".join([
        set_(SET_F64, picks(params_f[0]), RIGHT, values(real(ONE))),
        set_(SET_F64, picks(params_f[0]), b"\x01", values(real(ONE))),
        set_(SET_F64, picks(params_f[0], b"\xe2"), RIGHT, values(real(NAN), real(INF))),
        set_(SET_I32, picks(*params_i[:2]), RIGHT, values(b"\x01", b"\x06")),
        set_(SET_BOOL, picks(*params_b[:2]), RIGHT, values(b"\xaa", b"\x02")),
        set_(SET_STR, picks(*strings), RIGHT, values(b"\x00")) if strings else b"",
        set_(SET_STR, picks(*strings), RIGHT, values(b"\x02")) if strings else b"",
        enter_init(0, real(ZERO), real(ZERO), real(ZERO)),
        get(GET_F64, picks(params_f[0]), b"\x11"),
        get(GET_I32, picks(*params_i)),
        get(GET_BOOL, picks(*params_b)),
        get(GET_STR, picks(*strings)) if strings else get(GET_STR, picks(b"\x00")),
        *[other(True, w, picks(b"\xe0", b"\xe1")) for w in range(10)],
        *[other(False, w, picks(b"\xe3"), RIGHT, 0xaa) for w in range(10)],
        *[other(True, w, picks()) for w in range(10)],
        *[null_arrays(w, 2) for w in range(16)],
        EXIT_INIT,
        set_(SET_F64, picks(params_f[0]), RIGHT, values(real(ONE))),
        set_(SET_F64, picks(*inputs), RIGHT, values(real(NAN), raw_real(-1e-310))),
        step(), get(GET_F64, picks(*inputs)),
    ])
    inst = b"".join([
        instantiate(0, 0, 0), EXIT_INIT,
        instantiate(0, 0, 1), instantiate(0, 0, 2),
        instantiate(RIGHT_TOKEN | EVENT_MODE | LOGGING_ON | LOGGER),
        instantiate(RIGHT_TOKEN | LOGGING_ON | LOGGER, 1), instantiate(RIGHT_TOKEN, 2),
        instantiate(RIGHT_TOKEN, 3), instantiate(RIGHT_TOKEN | 0x70, 4, 0, 1),
        instantiate(RIGHT_TOKEN | LOGGER, 5, 0, 2), instantiate(RIGHT_TOKEN | LOGGER, 0, 0, 3),
        enter_init(3, real(TENTH), real(NAN), real(INF)),
        free_instance(0),
        enter_init(2, real(ZERO), real(ZERO), real(TENTH)), EXIT_INIT,
        step(real(TENTH)), step(),
    ])
    states = b"".join([
        get_state(0), enter_init(0, real(ZERO), real(ONE), real(ZERO)), get_state(1),
        set_state(0), step(), EXIT_INIT, set_state(1), EXIT_INIT, step(), get_state(2),
        step(), step(), set_state(2), get_state(2), free_state(1), set_state(1),
        set_state(3), free_state(3), TERMINATE, get_state(3), set_state(2), step(),
        RESET, set_state(3), free_state(2), free_instance(1),
    ])
    for name, data in (("normal-run", normal), ("logging-and-refused", logging),
                       ("types", types), ("instantiate", inst), ("fmu-states", states)):
        with open(f"{corpus}/{target}/seed-{name}", "wb") as f:
            f.write(data)
PY
echo "fuzz seeds written to $C" >&2
