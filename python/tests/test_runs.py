"""sphdem.runs: deck runs, several at a time (a stand-in script plays LAMMPS)."""
import os
import stat
import sys
import tempfile
import unittest

from sphdem import frozen_copy, run_deck, run_many

# a stand-in for lmp: writes its arguments to args.TAG in its working directory; exits 3 when
# it is given -var fail 1
FAKE = '''#!{python}
import sys
args = sys.argv[1:]
tag = args[args.index('tag') + 1]
open('args.' + tag, 'w').write(' '.join(args))
if 'fail' in args:
    print('ERROR: told to fail')
    sys.exit(3)
'''


class TestRuns(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        self.lmp = os.path.join(self.d, 'fake_lmp')
        with open(self.lmp, 'w') as fh:
            fh.write(FAKE.format(python=sys.executable))
        os.chmod(self.lmp, os.stat(self.lmp).st_mode | stat.S_IEXEC)
        self.deck = os.path.join(self.d, 'in.deck')
        with open(self.deck, 'w') as fh:
            fh.write('print hello\n')

    def tearDown(self):
        self.tmp.cleanup()

    def test_frozen_copy(self):
        out = os.path.join(self.d, 'out')
        copy = frozen_copy(self.deck, out)
        self.assertEqual(copy, os.path.join(out, 'in.deck'))
        with open(self.deck, 'a') as fh:
            fh.write('print changed\n')
        self.assertEqual(open(copy).read(), 'print hello\n')

    def test_run_deck_arguments(self):
        tag, sec = run_deck(self.lmp, self.deck, self.d, 'a1', {'wh': 4, 'cpl': 'sph'},
                            ('-var', 'srcdir', '/x'))
        self.assertEqual(tag, 'a1')
        self.assertGreaterEqual(sec, 0.0)
        args = open(os.path.join(self.d, 'args.a1')).read().split()
        self.assertEqual(args[:2], ['-in', self.deck])
        self.assertEqual(args[args.index('-log') + 1], os.path.join(self.d, 'log.a1'))
        joined = ' '.join(args)
        for want in ('-screen none', '-var tag a1', '-var srcdir /x', '-var wh 4', '-var cpl sph'):
            self.assertIn(want, joined)

    def test_run_many_order_and_failure(self):
        jobs = [(f'j{k}', {'k': k}) for k in range(5)]
        done = list(run_many(self.lmp, self.deck, self.d, jobs, nproc=2))
        self.assertEqual([t for t, _ in done], [f'j{k}' for k in range(5)])
        for k in range(5):
            self.assertTrue(os.path.exists(os.path.join(self.d, f'args.j{k}')))
        with self.assertRaises(RuntimeError):
            list(run_many(self.lmp, self.deck, self.d, [('bad', {'fail': 1})], nproc=1))


if __name__ == '__main__':
    unittest.main()
