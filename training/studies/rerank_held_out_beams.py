#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Offline study: can a discriminative reranker, trained on leak-free held-out beams, rank the
lifted translator's finished readings better than the networks do?

Input: the beams of the shipped files on the test rows of every split, as
`L2L_DUMP_BEAMS=DIR build-train/l2l-train eval DATA 'models/lifted_{split}.l2lw' SPLIT...`
writes them (DIR/SPLIT.tsv; one line per test row: split, csv_row, pattern, nprops, utterance,
clause fields, then per reading `log_prob;correct;patterns;formula`, best first).

For a target split S, the training examples are the other splits' test sentences that are not
among S's test sentences, each with the beam its own split's model produced: those sentences
are in S's training rows, and the model that read them never saw them. The reranker is a
log-linear model over a sentence's readings (softmax, trained to put its mass on the correct
ones; AdaGrad, L2), scored on S's test rows like `l2l-train eval` does.

Features (MODE letters; the log-probability, the rank and the reading's pattern are always on):
  U  the command's words x the reading's pattern
  B  the command's word pairs x the reading's pattern
  R  the one or two words before each place x the reading's pattern x that place's position
     among the reading's arguments (roles: "as soon as b" -> b is the trigger)

Usage: rerank_held_out_beams.py DIR TARGETS POOL [L2 [WEIGHTING]]
  TARGETS  comma-separated split names (utt_0.2_0,...), POOL comma-separated name prefixes of
  the dumps to train on (utt or utt,ltl_formula), WEIGHTING one|rows|sqrt (a training
  sentence's weight: 1, its number of test rows, or the root of it); MODE from the environment.
"""
import collections
import glob
import math
import os
import random
import sys

LETTERS = set('abcdh')
MODE = os.environ.get('MODE', 'UBR')


def load(path):
    """The dump of one split: csv_row -> sentence (its first row's readings, the rows' labels)."""
    sents = {}
    for line in open(path):
        f = line.rstrip('\n').split('\t')
        if len(f) < 7:
            continue
        split, row, pattern, nprops, utt = f[:5]
        readings = []
        for c in f[6:]:
            lp, good, kinds, ltl = c.split(';', 3)
            readings.append((float(lp), int(good), kinds, ltl))
        s = sents.setdefault(int(row), {'pattern': pattern, 'n': int(nprops), 'rows': 0,
                                        'utt': utt, 'readings': readings,
                                        'correct': [0] * len(readings)})
        s['rows'] += 1
        if len(readings) == len(s['readings']):  # the rows are the same sentence, letters permuted
            for i, c in enumerate(readings):
                s['correct'][i] += c[1]
    return sents


def features(words, slot, rank, reading, top_lp):
    lp, _, kinds, ltl = reading
    k = kinds.split(',')[0]
    ft = collections.Counter()
    ft['lp'] = lp - top_lp
    ft['rank%d' % min(rank, 3)] = 1
    order = []  # the reading's places in the order its formula names them
    for t in ltl.split():
        t = slot.get(t, t)
        if t.startswith('P') and t not in order:
            order.append(t)
    identity = ''.join(o[1:] for o in order) == ''.join(str(j) for j in range(len(order)))
    ft['k=' + k] = 1
    ft['kn=%s/%d' % (k, len(order))] = 1
    ft['kid=%s/%s' % (k, identity)] = 1
    w = ['P' if x.startswith('P') and x[1:].isdigit() else x for x in words]
    if 'U' in MODE:
        for x in set(w):
            ft['u:%s|%s' % (x, k)] += 1
    if 'B' in MODE:
        for a, b in set(zip(w, w[1:])):
            ft['b:%s_%s|%s' % (a, b, k)] += 1
    if 'R' in MODE:
        for j, x in enumerate(words):
            if x in order:
                role = order.index(x)
                prev = w[j - 1] if j > 0 else '<s>'
                prev2 = (w[j - 2] if j > 1 else '<s>') + '_' + prev
                ft['r1:%s|%s|%d' % (prev, k, role)] += 1
                ft['r2:%s|%s|%d' % (prev2, k, role)] += 1
    return ft


def examples(sents):
    out = []
    for s in sents.values():
        letters = set()
        for r in s['readings']:
            letters |= {t for t in r[3].split() if t in LETTERS}
        slot, words = {}, []
        for t in s['utt'].split():  # places numbered by first mention, as the networks do
            if t in letters:
                slot.setdefault(t, 'P%d' % len(slot))
                words.append(slot[t])
            else:
                words.append(t)
        top = s['readings'][0][0]
        out.append((s, [(features(words, slot, i, r, top), s['correct'][i] / s['rows'])
                        for i, r in enumerate(s['readings'])]))
    return out


def score(w, ft):
    return sum(w.get(k, 0.0) * v for k, v in ft.items())


def train(data, l2, weight, epochs=30, rate=0.1):
    w = collections.defaultdict(float)
    w['lp'] = 1.0
    g2 = collections.defaultdict(float)
    ex = [(s, cs) for s, cs in data if len(cs) > 1 and any(g > 0.5 for _, g in cs)]
    for epoch in range(epochs):
        random.Random(epoch).shuffle(ex)
        for s, cs in ex:
            sc = [score(w, f) for f, _ in cs]
            m = max(sc)
            p = [math.exp(x - m) for x in sc]
            z = sum(p)
            p = [x / z for x in p]
            good = [g > 0.5 for _, g in cs]
            zg = sum(pi for pi, gi in zip(p, good) if gi)
            q = [pi / zg if gi else 0.0 for pi, gi in zip(p, good)]
            grad = collections.defaultdict(float)
            for (f, _), pi, qi in zip(cs, p, q):
                for k, v in f.items():
                    grad[k] += (pi - qi) * v
            for k, g in grad.items():
                g = g * weight(s) + l2 * w[k] / len(ex)
                g2[k] += g * g
                w[k] -= rate * g / (math.sqrt(g2[k]) + 1e-8)
    return w


def accuracy(w, data):
    """(before, after) on the rows, (before, after) on the sentences, in %."""
    rb = ra = n = sb = sa = 0
    for s, cs in data:
        best = max(range(len(cs)), key=lambda i: score(w, cs[i][0]))
        rb += cs[0][1] * s['rows']
        ra += cs[best][1] * s['rows']
        n += s['rows']
        sb += cs[0][1]
        sa += cs[best][1]
    return 100 * rb / n, 100 * ra / n, 100 * sb / len(data), 100 * sa / len(data)


def main():
    d, targets, pool = sys.argv[1], sys.argv[2].split(','), sys.argv[3].split(',')
    l2 = float(sys.argv[4]) if len(sys.argv) > 4 else 10.0
    weighting = sys.argv[5] if len(sys.argv) > 5 else 'one'
    weight = {'one': lambda s: 1.0, 'rows': lambda s: s['rows'] / 20.0,
              'sqrt': lambda s: math.sqrt(s['rows'] / 5.0)}[weighting]
    dumps = {os.path.basename(p)[:-4]: load(p) for p in sorted(glob.glob(d + '/*.tsv'))}
    before = after = 0.0
    for t in targets:
        held = set(dumps[t])
        pooled = []
        informative = 0
        for name, sents in dumps.items():
            if name == t or not any(name.startswith(p) for p in pool):
                continue
            kept = {k: v for k, v in sents.items() if k not in held}
            informative += sum(1 for s in kept.values() if s['correct'][0] < s['rows']
                               and any(c > 0 for c in s['correct'][1:]))
            pooled += examples(kept)
        w = train(pooled, l2, weight)
        rb, ra, sb, sa = accuracy(w, examples(dumps[t]))
        tb, ta, _, _ = accuracy(w, pooled)
        print('%-12s rows %.2f -> %.2f %%  sentences %.2f -> %.2f %%  (training beams %d, '
              'gold in the beam but not first %d; on them %.2f -> %.2f %%)'
              % (t, rb, ra, sb, sa, len(pooled), informative, tb, ta))
        before += rb
        after += ra
    print('mean %.2f -> %.2f %%' % (before / len(targets), after / len(targets)))


if __name__ == '__main__':
    main()
