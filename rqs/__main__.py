"""`python3 -m rqs`: the shell (rqs.shell.main).

`-m` puts the current directory first on sys.path, so a stray `numpy.py` or
`scipy.py` where the user happens to stand would be imported instead of the
real package. rqs's own modules are found through the package itself, so the
entry goes before anything else is imported (`python3 -P -m rqs` and the `rqs`
command never add it).
"""

import os
import sys

if not sys.flags.safe_path and sys.path and sys.path[0] in ("", os.getcwd()):
    del sys.path[0]

from rqs.shell import main  # noqa: E402  (after the sys.path fix, on purpose)

raise SystemExit(main())
