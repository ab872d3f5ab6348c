#!/usr/bin/env python3
"""Fails if any installed file names the source or the build tree.

    check_no_tree_paths.py <prefix> <source dir> <build dir>

Every file under the prefix is read as bytes (binaries included: libraries,
the app, the Python extension, the FMU's shared object) and searched for
each tree's path, as given and with symbolic links resolved; a zip archive
(the FMU) is searched member by member as well, since its members are
compressed. A symbolic link is checked by its target too. The output names
every offending file, the path found and the text around it. Exit 1 if any.
"""

import os
import pathlib
import sys
import zipfile


def needles(paths):
    found = set()
    for path in paths:
        for form in (os.path.abspath(path), os.path.realpath(path)):
            found.add(form.rstrip("/").encode())
    # A longer needle that contains a shorter one adds nothing.
    return sorted(n for n in found if not any(o != n and o in n for o in found))


def context(data, at, needle):
    start = max(0, at - 40)
    end = min(len(data), at + len(needle) + 40)
    return data[start:end].decode("latin-1").encode("unicode_escape").decode()


def search(name, data, wanted, problems):
    for needle in wanted:
        at = data.find(needle)
        if at >= 0:
            problems.append(f"{name}: contains {needle.decode()} (... {context(data, at, needle)} ...)")


def main():
    prefix = pathlib.Path(sys.argv[1])
    wanted = needles(sys.argv[2:])
    problems = []
    files = 0
    for root, dirs, names in os.walk(prefix):
        for name in dirs + names:
            path = pathlib.Path(root) / name
            if path.is_symlink():
                search(f"{path} (link)", os.readlink(path).encode(), wanted, problems)
                continue
            if not path.is_file():
                continue
            files += 1
            data = path.read_bytes()
            search(str(path), data, wanted, problems)
            if zipfile.is_zipfile(path):
                with zipfile.ZipFile(path) as archive:
                    for member in archive.namelist():
                        search(f"{path}:{member}", archive.read(member), wanted, problems)
    if files < 20:
        problems.append(f"only {files} files under {prefix}: not an install")
    for problem in problems:
        print("FAILED:", problem)
    if problems:
        return 1
    print(f"{files} installed files under {prefix}: none names "
          + " or ".join(n.decode() for n in wanted))
    return 0


if __name__ == "__main__":
    sys.exit(main())
