#!/usr/bin/env python3
"""Checks the source tree's layering (docs/ARCHITECTURE.md): which folder may include which,
no include cycle between modules (a module is a header and its .cpp), the engine (core, physics,
lab) free of Qt, OSG and Qwt, and no comment pointing outside the repository or to README
sections. Prints every violation with its file and line; exit status 1 when there is any.

    scripts/check_layers.py [ROOT]
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..'))

# Each layer and the layers its files may include (its own included).
ALLOWED = {
    'core': {'core'},
    'physics': {'core', 'physics'},
    'lab': {'core', 'physics', 'lab'},
    'widgets/plots': {'widgets/plots'},
    'widgets/figures': {'core', 'physics', 'lab', 'widgets/plots', 'widgets/figures'},
    'widgets/scene': {'core', 'physics', 'lab', 'widgets/plots', 'widgets/scene'},
    'widgets/workbench': {'core', 'physics', 'lab', 'widgets/plots', 'widgets/figures', 'widgets/scene',
                          'widgets/workbench'},
    'app': {'core', 'physics', 'lab', 'widgets/plots', 'widgets/figures', 'widgets/scene', 'widgets/workbench',
            'app'},
    'python': {'core', 'physics', 'lab', 'python'},
}
ENGINE = ('core', 'physics', 'lab')
NO_GUI = ENGINE + ('python',)  # the engine, and the Python module built on it
GUI_HEADER = re.compile(r'#\s*include\s*<(Q[A-Za-z]|qwt|osg|OpenThreads)')
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)
OUTSIDE = re.compile(r'shared/SPEC|\bSPEC\b|README[ ,]*"')


def layer_of(path):
    for name in sorted(ALLOWED, key=len, reverse=True):
        if path == name or path.startswith(name + '/'):
            return name
    return None


def sources():
    for top in ALLOWED:
        base = os.path.join(ROOT, top)
        for d, _, files in os.walk(base):
            for f in sorted(files):
                if f.endswith(('.h', '.cpp')):
                    yield os.path.relpath(os.path.join(d, f), ROOT)


def module(path):
    return os.path.splitext(path)[0]


def cycles(graph):
    """Strongly connected components of more than one module (Tarjan, iterative)."""
    index, low, on, stack, out, counter = {}, {}, set(), [], [], [0]
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = counter[0]
        counter[0] += 1
        stack.append(start)
        on.add(start)
        while work:
            v, it = work[-1]
            nxt = next(it, None)
            if nxt is not None:
                if nxt not in graph:
                    continue
                if nxt not in index:
                    index[nxt] = low[nxt] = counter[0]
                    counter[0] += 1
                    stack.append(nxt)
                    on.add(nxt)
                    work.append((nxt, iter(sorted(graph[nxt]))))
                elif nxt in on:
                    low[v] = min(low[v], index[nxt])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return out


def main():
    problems = []
    graph = {}
    for path in sources():
        text = open(os.path.join(ROOT, path), encoding='utf-8').read()
        layer = layer_of(path)
        mod = module(path)
        graph.setdefault(mod, set())
        for n, line in enumerate(text.split('\n'), 1):
            m = INCLUDE.match(line)
            if m:
                target = m.group(1)
                if not os.path.exists(os.path.join(ROOT, target)):
                    problems.append(f'{path}:{n}: "{target}" is not a path from the project root')
                    continue
                tl = layer_of(target)
                if tl is None or tl not in ALLOWED[layer]:
                    problems.append(f'{path}:{n}: {layer} may not include {target}')
                if module(target) != mod:
                    graph[mod].add(module(target))
            if layer.split('/')[0] in NO_GUI and GUI_HEADER.search(line):
                problems.append(f'{path}:{n}: {layer} (no GUI) includes a GUI header: {line.strip()}')
            if OUTSIDE.search(line):
                problems.append(f'{path}:{n}: points outside the repository or to a README section: {line.strip()}')
    for comp in cycles(graph):
        problems.append('include cycle between modules: ' + ' -> '.join(comp))
    for top in NO_GUI:
        cm = os.path.join(ROOT, top, 'CMakeLists.txt')
        if not os.path.exists(cm):
            continue
        for n, line in enumerate(open(cm, encoding='utf-8'), 1):
            if re.search(r'Qt5::|Qwt|QWT|OSG|hexplots|hexgui|hexfigures', line) and not line.lstrip().startswith('#'):
                problems.append(f'{top}/CMakeLists.txt:{n}: {top} (no GUI) links a GUI library: {line.strip()}')
    for p in problems:
        print(p)
    print(f'check_layers: {len(problems)} problem(s) in {ROOT}', file=sys.stderr)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
