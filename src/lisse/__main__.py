import sys

from .cli import main

if __name__ == "__main__":  # not when a worker process of `lisse validate --jobs` imports it
    sys.exit(main())
