"""Writes the man page f111sim.1 from the CLI's own help (issue 28).

Runs `f111sim --help` and `f111sim <command> --help` for every subcommand it
lists (and theirs: `export acmi`), so that the page covers every command the
program has and says what its --help says; nothing is listed by hand. The
help texts name documentation paths of the build tree; --replace turns them
into the installed ones. Run by cmake/docs.cmake at build time:

  make_manpage.py F111SIM OUT [--replace FROM TO] [--doc-dir DIR] [--data-dir DIR]
"""
import argparse
import os
import re
import subprocess
import sys

SECTION = re.compile(r"^([A-Z][A-Za-z ]*):$")
ENTRY = re.compile(r"^  (\S.*)$")
DESCRIPTION_COLUMN = 30
NAME_KEYWORDS = ("Excludes:", "Needs:", "REQUIRED", "TEXT", "FLOAT", "INT", "UINT")


def roff_text(text):
    """A line of text for groff: backslashes escaped, characters outside
    ASCII as groff's \\[uXXXX] (so that no input encoding is assumed), a
    leading dot or quote neutralised."""
    out = text.replace("\\", "\\e")
    out = "".join(ch if ord(ch) < 128 else f"\\[u{ord(ch):04X}]" for ch in out)
    out = out.replace("-", "\\-")
    if out.startswith((".", "'")):
        out = "\\&" + out
    return out


def help_of(app, words, replacements):
    """The help text of `f111sim WORDS --help`, as argv[0] "f111sim"."""
    result = subprocess.run(["f111sim", *words, "--help"], executable=app, capture_output=True,
                            text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"make_manpage.py: f111sim {' '.join(words)} --help exited "
                 f"{result.returncode}: {result.stderr}")
    text = result.stdout
    for old, new in replacements:
        text = text.replace(old, new)
    return text


def parse_help(text):
    """CLI11's layout: description lines, "Usage: ...", then sections
    ("Options:", "Subcommands:", ...) of entries whose name starts at column 2
    and whose description starts at column 30 (continuations indented to it;
    a long name puts the description on the next line)."""
    description, usage, sections = [], "", []
    lines = text.rstrip("\n").split("\n")
    i = 0
    while i < len(lines) and not lines[i].startswith("Usage:"):
        description.append(lines[i])
        i += 1
    if i == len(lines):
        sys.exit("make_manpage.py: no 'Usage:' line in the help text")
    usage = lines[i][len("Usage:"):].strip()
    for line in lines[i + 1:]:
        if not line.strip():
            continue
        header = SECTION.match(line)
        if header:
            sections.append((header.group(1), []))
            continue
        if not sections:
            sys.exit(f"make_manpage.py: text outside a section: {line!r}")
        entries = sections[-1][1]
        if line.startswith(" " * DESCRIPTION_COLUMN) and entries:
            entries[-1][1].append(line.strip())
            continue
        entry = ENTRY.match(line)
        if not entry:
            sys.exit(f"make_manpage.py: unexpected help line: {line!r}")
        entries.append(split_entry(line, next_line_continues(lines, line)))
    return description, usage, sections


def next_line_continues(lines, line):
    at = lines.index(line)
    return at + 1 < len(lines) and lines[at + 1].startswith(" " * DESCRIPTION_COLUMN)


def split_entry(line, continued):
    """An entry's name and the first line of its description. CLI11 pads a
    name shorter than the column to it and starts the description there;
    a longer name ends the line and the description follows. A space that
    happens to fall before the column inside a long name ("--mach FLOAT in
    [0 - 5] Excludes: ...") is told apart by what follows it: descriptions
    start with a capital, and not with one of CLI11's name keywords."""
    rest = line[DESCRIPTION_COLUMN:]
    fits = len(line) > DESCRIPTION_COLUMN and line[DESCRIPTION_COLUMN - 1] == " "
    looks_like_text = rest[:1].isupper() and not rest.startswith(NAME_KEYWORDS)
    if fits and (looks_like_text or not continued):
        return line[2:DESCRIPTION_COLUMN].rstrip(), [rest.strip()]
    return line[2:].rstrip(), []


def subcommands(sections):
    for title, entries in sections:
        if title == "Subcommands":
            return [name.split()[0] for name, _ in entries]
    return []


def lines_paragraph(lines):
    """The help's lines filled to the page width, a sentence that ends a line
    ending the output line too (the help's "Exit status ...", "See ..."
    lines stay lines of their own)."""
    out = []
    for line in (line.strip() for line in lines):
        if line:
            out.append(roff_text(line))
            if line.endswith((".", ":", ")")) and not line.endswith("..."):
                out.append(".br")
    return out


def command_page(words, description, usage, sections):
    out = [f'.SS "f111sim {" ".join(words)}"']
    out += lines_paragraph(description)
    out += [".PP", f"\\fBUsage:\\fR {roff_text(usage)}"]
    for title, entries in sections:
        out += [".PP", f"\\fI{roff_text(title)}:\\fR"]
        for name, text in entries:
            out += [".TP", f"\\fB{roff_text(name)}\\fR"] + lines_paragraph(text)
    return out


def walk(app, words, replacements, pages, seen):
    description, usage, sections = parse_help(help_of(app, words, replacements))
    if words:
        pages.append(command_page(words, description, usage, sections))
    seen.append(words)
    for name in subcommands(sections):
        walk(app, words + [name], replacements, pages, seen)
    return description


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("app")
    parser.add_argument("out")
    parser.add_argument("--replace", nargs=2, action="append", default=[])
    parser.add_argument("--doc-dir", default="share/doc/f111sim")
    parser.add_argument("--data-dir", default="share/f111sim")
    args = parser.parse_args()
    version = subprocess.run(["f111sim", "--version"], executable=args.app, capture_output=True,
                             text=True, check=True).stdout.strip()
    pages, seen = [], []
    top = walk(args.app, [], args.replace, pages, seen)
    commands = [words for words in seen if words]
    if not commands:
        sys.exit("make_manpage.py: f111sim --help lists no subcommand")
    doc, data = roff_text(args.doc_dir), roff_text(args.data_dir)
    out = [
        f'.TH F111SIM 1 "" "{roff_text(version)}" "User Commands"',
        ".nh",
        ".ad l",
        ".SH NAME",
        "f111sim \\- F\\-111C flight dynamics and manoeuvre controller (after DSTO\\-RR\\-0129)",
        ".SH SYNOPSIS",
    ]
    for words in commands:
        out += [f"\\fBf111sim {roff_text(' '.join(words))}\\fR [\\fIOPTIONS\\fR]", ".br"]
    out += ["\\fBf111sim\\fR \\fB\\-\\-help\\fR | \\fB\\-\\-version\\fR", ".SH DESCRIPTION"]
    out += lines_paragraph(top)
    out += [".PP", "Every command takes \\fB\\-\\-help\\fR; what it prints is the section of the "
            "command below (this page is generated from it)."]
    out += [".SH COMMANDS"]
    for page in pages:
        out += page
    out += [
        ".SH EXIT STATUS",
        ".TP", "\\fB0\\fR", "success",
        ".TP", "\\fB2\\fR",
        "bad usage or bad input: the message on stderr names the file or option, the field, "
        "the value and what is allowed",
        ".TP", "\\fB1\\fR", "a failure during a run (the outputs written so far are kept)",
        ".SH ENVIRONMENT",
        ".TP", "\\fBF111_DATA_DIR\\fR",
        "the folder of the shipped data (database/, scenarios/, tracks); by default "
        f"{data}, found relative to the installed program",
        ".SH FILES",
        ".TP", f"\\fI{data}/scenarios/\\fR",
        "the report's example scenarios (Appendix E, Tables 8\\(en18); their \\fI$schema\\fR "
        "points at the installed schema",
        ".TP", f"\\fI{doc}/\\fR",
        "the documentation: scenarios.md (the scenario file), embedding.md (the C++ library), "
        "c_api.md, python.md, visualisation.md, batch.md, tuning.md, ... and "
        "scenario.schema.json (the JSON Schema of scenario files)",
        ".SH SEE ALSO",
        f"\\fI{doc}/scenarios.md\\fR, \\fI{doc}/embedding.md\\fR",
    ]
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="ascii") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
