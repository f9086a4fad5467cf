#!/usr/bin/env python3
"""Undo, in a NEW report.md, the deliberate additions/changes (each named by its commit); print the result.
If the output equals the OLD report.md byte for byte, every other byte is unchanged."""
import re, sys
t = open(sys.argv[1]).read()
# 321b40a: default kernel became BatchedF32, so an explicit Batched is now a non-default setting and listed
t = re.sub(r"(?m)^(Model settings: .*?), kernel=Batched$", r"\1", t)
# aa9cd04: best agent by the shipping rule (sentence rewritten)
t = re.sub(r'(?m)^The paper\'s best, and above it \(issue #5\)\. "Best agent" is the shipping rule\'s: .*?; here agent (\d+) of the batteries; .*?\. At (\d+) reps\.$',
           r'The paper' + "'" + r's best, and above it (issue #5); "best agent" is agent \1 of the batteries, at \2 reps.', t)
# 23fa200: intervals in the targets table
t = t.replace("| target | ours [95 % interval] | met |", "| target | ours | met |")
t = re.sub(r" \[-?\d+\.\d+, -?\d+\.\d+\]", "", t)
# fe08f4e: 'What the learners learnt' section
t = re.sub(r"(?ms)^## What the learners learnt\n.*?(?=^## )", "", t)
# 9259e87: 'Imitating runs' section (the imitation stage), at the end
t = re.sub(r"(?s)\n## Imitating runs\n.*\Z", "", t)
# f743007: printed 95 % intervals (Table 1 lines, Table 2 blocks, sweep blocks, footnote)
t = re.sub(r"(?m)^  95% [FB]: .*\n", "", t)
t = re.sub(r"(?m)^ *95%: Wilson interval.*\n", "", t)
t = re.sub(r"(?m)^95%   S .*\n(?:^(?:FL|FR|BL|BR)    .*\n)+", "", t)
t = re.sub(r"(?m)^   L     FL S 95%.*\n(?:^ +\d+    \d.*\n)+", "", t)
# 5b82e02: S_still column and its footnote
t = re.sub(r"(?m)^(group .* S_control) S_still$", r"\1", t)
t = re.sub(r"(?m)^((?:FL|FR|BL|BR)     .*\d)   \d\.\d{3}$", r"\1", t)
t = re.sub(r"(?m)^S_still: the same trials with a still demonstrator.*\n", "", t)
# 437dcae / a0dd280: --publish layout saved/replications/seed-S/
t = re.sub(r"--publish saved/replications/seed-\d+`", "--publish saved`", t)
t = re.sub(r"G=saved/replications/seed-\d+/champions/phase2/(agent-\d+\.ron) C=saved/replications/seed-\d+/config-2\.ron",
           r"G=saved/champions/phase2/\1 C=saved/replication/config-2.ron", t)
sys.stdout.write(t)
