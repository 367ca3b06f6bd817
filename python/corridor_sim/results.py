"""Study results as pandas DataFrames."""

import os

import pandas


def records_frame(records):
    """Trial records (dicts, as trials.jsonl holds them) as a DataFrame: one row a trial, the
    trajectory kept as a list per row."""
    return pandas.DataFrame.from_records(records)


def read_study(folder):
    """A study folder's results: (trials, summary) DataFrames from trials.jsonl and summary.csv.

    The folder is what `corridor-sim study ... --out DIR` wrote. Raises FileNotFoundError naming
    the file when one is missing.
    """
    trials_file = os.path.join(folder, "trials.jsonl")
    summary_file = os.path.join(folder, "summary.csv")
    for path in (trials_file, summary_file):
        if not os.path.isfile(path):
            raise FileNotFoundError(path + ": not a study folder's file")
    trials = pandas.read_json(trials_file, lines=True, dtype={"seed": "uint64"})
    summary = pandas.read_csv(summary_file)
    return trials, summary
