#!/usr/bin/env bash
# Writes the seed corpora of the fuzz targets (fuzz/corpus/<target>/seed-*) from the real
# files of the tree: the model descriptions, the shipped SSD and SSVs (with their namespace
# prefixes, without them and with others), a DEM force table, a study.toml, the LIGGGHTS
# output fixtures, FMU archives (our FMUs without their large libraries, the test FMU
# stair with its library) and ELF/PE files. Idempotent; the fuzzers add their own inputs
# beside these. Usage: scripts/fuzz_seeds.sh (after scripts/package.sh)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
C=fuzz/corpus
mkdir -p $C/{model_description,ssd,ssv,force_table,study_toml,dem_parse,fmu_archive,binary_check,fmi_boom,fmi_pipeline_force}

cp modelDescription/Boom.xml $C/model_description/seed-Boom.xml
cp modelDescription/PipelineForce.xml $C/model_description/seed-PipelineForce.xml
cp cosim/tests/fixtures/stair/modelDescription.xml $C/model_description/seed-stair.xml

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
echo "fuzz seeds written to $C" >&2
