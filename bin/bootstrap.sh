# Sourced by bin/clothsep and bin/test: makes sure the system library, the
# virtual environment and the package (with extras "$CLOTHSEP_EXTRAS") are
# installed, doing only what is missing.  Idempotent and quiet when nothing
# is to do.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${CLOTHSEP_VENV:-$ROOT/.venv}"
PY="${PYTHON:-python3}"

need_apt=()
# open3d cannot be imported without libusb-1.0.
dpkg -s libusb-1.0-0 >/dev/null 2>&1 || need_apt+=(libusb-1.0-0)
# Debian's own python3 makes virtual environments only with python3-venv.
if [ ! -x "$VENV/bin/python" ] && ! "$PY" -c "import ensurepip, venv" >/dev/null 2>&1; then
    need_apt+=(python3-venv)
fi
if [ ${#need_apt[@]} -gt 0 ]; then
    echo "bootstrap: installing system packages: ${need_apt[*]}" >&2
    if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
    $SUDO apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

if [ ! -x "$VENV/bin/python" ]; then
    echo "bootstrap: creating virtual environment $VENV" >&2
    "$PY" -m venv "$VENV"
fi

extras="${CLOTHSEP_EXTRAS:-}"
stamp="$VENV/.clothsep-installed${extras:+-$extras}"
want="$(cat "$ROOT/pyproject.toml" | sha256sum | cut -d' ' -f1)"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    echo "bootstrap: installing clothsep${extras:+[$extras]} into $VENV" >&2
    log="$(mktemp)"
    if ! "$VENV/bin/python" -m pip install -q --disable-pip-version-check -e "$ROOT${extras:+[$extras]}" >"$log" 2>&1; then
        grep -v "is ignored: it is neither a file nor a directory" "$log" >&2 || true
        echo "bootstrap: pip install failed" >&2
        exit 1
    fi
    rm -f "$log"
    # An editable install leaves the package's own modules uncompiled; where
    # PYTHONDONTWRITEBYTECODE is set every command would compile them again
    # (about 60 ms of `clothsep model check`).
    "$VENV/bin/python" -m compileall -q "$ROOT/twin" "$ROOT/perception" "$ROOT/planning" "$ROOT/behaviors" >/dev/null
    "$VENV/bin/python" -c "import planning, perception, twin, behaviors, open3d, pybullet, py_trees, gymnasium, pomdp_py"
    echo "$want" > "$stamp"
fi
export PATH="$VENV/bin:$PATH"
