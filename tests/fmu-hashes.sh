#!/usr/bin/env bash
# tests/fmu-hashes.sh FMU...: one line "sha256  FMU[:member]" per FMU and per
# binary inside it (binaries/linux64/*.so, binaries/win64/*.dll), so that two
# builds compare per platform (tests/run-all.sh's reproducibility step).
set -euo pipefail
python3 - "$@" <<'PY'
import hashlib, sys, zipfile
for fmu in sys.argv[1:]:
    print(hashlib.sha256(open(fmu, "rb").read()).hexdigest(), fmu)
    with zipfile.ZipFile(fmu) as zf:
        for name in sorted(zf.namelist()):
            if name.startswith("binaries/"):
                print(hashlib.sha256(zf.read(name)).hexdigest(), f"{fmu}:{name}")
PY
