#!/usr/bin/env python3
"""Checks that every relative link and image in the repository's Markdown files resolves.

Usage: scripts/check_doc_links.py [ROOT]   (default: the repository root)

A link is [text](target) or ![alt](target) outside code blocks and code spans. External
links (http, https, mailto) are skipped. A target's file must exist; a #fragment must name a
heading of that file, spelled as GitHub spells heading anchors. Exits 1 and lists every
broken link, else prints how many were checked.
"""
import os
import re
import subprocess
import sys

LINK = re.compile(r'!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+"[^"]*")?\)')


def slug(heading):
    text = re.sub(r'`([^`]*)`', r'\1', heading.strip()).lower()
    text = re.sub(r'\[([^\]]*)\]\([^)]*\)', r'\1', text)
    text = re.sub(r'[^\w\- ]', '', text)
    return text.replace(' ', '-')


def anchors(path):
    found, seen, fence = set(), {}, False
    for line in open(path, encoding='utf-8'):
        if line.startswith('```'):
            fence = not fence
            continue
        m = re.match(r'^(#+)\s+(.*?)\s*#*\s*$', line)
        if fence or not m:
            continue
        base = slug(m.group(2))
        n = seen.get(base, 0)
        seen[base] = n + 1
        found.add(base if n == 0 else f'{base}-{n}')
    return found


def links(path):
    fence = False
    for number, line in enumerate(open(path, encoding='utf-8'), 1):
        if line.lstrip().startswith('```'):
            fence = not fence
            continue
        if fence:
            continue
        line = re.sub(r'`[^`]*`', '', line)
        for m in LINK.finditer(line):
            yield number, m.group(1)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    files = subprocess.run(['git', 'ls-files', '--cached', '--others', '--exclude-standard', '*.md'],
                           cwd=root, capture_output=True, text=True, check=True).stdout.split()
    broken, checked, cache = [], 0, {}
    for rel in files:
        path = os.path.join(root, rel)
        if not os.path.exists(path):
            continue
        for number, target in links(path):
            if re.match(r'^[a-z]+:', target):
                continue
            checked += 1
            file_part, _, fragment = target.partition('#')
            dest = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if not os.path.exists(dest):
                broken.append(f'{rel}:{number}: {target}: no such file')
                continue
            if fragment and os.path.isfile(dest) and dest.endswith('.md'):
                if dest not in cache:
                    cache[dest] = anchors(dest)
                if fragment not in cache[dest]:
                    broken.append(f'{rel}:{number}: {target}: no heading #{fragment}')
    for line in broken:
        print(line)
    print(f'{checked} relative links in {len(files)} Markdown files, {len(broken)} broken')
    return 1 if broken else 0


if __name__ == '__main__':
    sys.exit(main())
