"""The README's example (tools/python/examples/train_predict.py) runs and says what the CLI says."""
import os
import subprocess
import sys

import support


def test_the_readme_example_predicts_what_agpush_predict_does():
    example = os.path.join(support.SOURCE, "tools", "python", "examples", "train_predict.py")
    readme = open(os.path.join(support.SOURCE, "README.md")).read()
    assert open(example).read() in readme, "the README's example is the file's text"
    r = subprocess.run([sys.executable, example, support.SMOKE, support.MILK, support.MILK_PUSH],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    label = r.stdout.split()[0]
    # The example's forest is the fixture's (same descriptor, trees and seed).
    rows = support.csv_rows(support.cli("predict", "--model", support.SMOKE_MODEL, "--cloud", support.MILK,
                                        "--trajectory", support.MILK_PUSH))
    assert label == rows[1][1]
