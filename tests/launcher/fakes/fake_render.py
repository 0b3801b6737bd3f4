"""A stand-in for fleet-render: records its arguments, writes the --out and --paths files."""

import sys

from fake_common import option, record


def main():
    argv = sys.argv[1:]
    record("render", argv)
    for flag in ("--out", "--paths"):
        path = option(argv, flag)
        if path:
            with open(path, "wb") as stream:
                stream.write(b"fake")
    return 0


if __name__ == "__main__":
    sys.exit(main())
