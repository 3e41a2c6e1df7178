import sys

try:
    from .cli import main
except KeyboardInterrupt:  # Ctrl-C in the first milliseconds: one line, as later
    sys.stderr.write("raysolve: stopped\n")
    sys.exit(130)

main()
