"""A fake of C++ SARSOP's ``pomdpsol`` for the tests: no solver in it.

It takes ``pomdpsol``'s command line (``FILE --timeout T --precision P -o OUT``),
checks that FILE exists, prints ``pomdpsol-tiger.txt`` (the output of a real
``pomdpsol`` run on Tiger, kept beside it) and writes an empty OUT.  Standard
library only, so any Python runs it.
"""

import sys
from pathlib import Path

args = sys.argv[1:]
model = Path(args[0])
if not model.is_file():
    print(f"fake pomdpsol: {model}: no such file", file=sys.stderr)
    sys.exit(1)
out = Path(args[args.index("-o") + 1]) if "-o" in args else Path("out.policy")
print((Path(__file__).parent / "pomdpsol-tiger.txt").read_text(), end="")
out.write_text("")
