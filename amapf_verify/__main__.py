import sys

from .cli import main

if __name__ == "__main__":  # guarded: worker processes started by "spawn" (Dask's nannies) re-import this module
    sys.exit(main())
