import sys

from vfo_py.cli import main

sys.exit(main())
