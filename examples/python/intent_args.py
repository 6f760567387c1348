"""The command line shared by the examples that run the intent pipeline (Fig. 1 and Fig. 2)."""

import argparse

import discern


def run_from_command_line(doc, picture):
    """Parses --regions, --vehicles, --seed, --t-max and --out (default `picture`), runs
    discern.intent.run with them and returns (the run, the arguments)."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--regions", type=int, default=4, help="N, the number of regions (4)")
    parser.add_argument("--vehicles", type=int, default=None, help="vehicles of the built-in data (150)")
    parser.add_argument("--seed", type=int, default=None, help="seed of the built-in data (1)")
    parser.add_argument("--t-max", type=int, default=None, help="largest T of the detection searches (256)")
    parser.add_argument("--out", default=picture, help="the picture to write")
    args = parser.parse_args()
    run = discern.intent.run(regions=(args.regions,), vehicles=args.vehicles, seed=args.seed, t_max=args.t_max)
    return run, args
