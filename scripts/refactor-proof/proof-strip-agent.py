#!/usr/bin/env python3
"""Remove from a NEW batteries/agent-K.ron the fields added by 5b82e02 (s_still/still), f743007 (runs/reps + sq sums) and the demonstrator field; print the rest."""
import re, sys
t = open(sys.argv[1]).read()
t = re.sub(r", s_still: (?:None|Some\([^()]*\)), still: (?:None|Some\(\(copy_trials: [^()]*sq: \([^()]*\)\)\))", "", t)
t = re.sub(r", (?:runs|reps): \d+, sq: \([^()]*\)", "", t)
t = re.sub(r", reps: \d+, sq_successes: \d+", "", t)
t = re.sub(r"(?m)^\s*demonstrator: Moving,\n", "", t)
sys.stdout.write(t)
