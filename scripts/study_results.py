"""What the study scripts share: the five leave-one-out sets, and one run's measured `eval --json`
(docs/results/STUDY/NAME.SPLIT.json, written by scripts/social_study.sh measure)."""
import json
import os

SETS = ("eth", "hotel", "univ", "zara1", "zara2")


def measured(study, name, split):
    """The eval's row of its one set, or None where the run is not measured."""
    path = f"docs/results/{study}/{name}.{split}.json"
    if not os.path.exists(path):
        return None
    return json.load(open(path))["sets"][0]


def best_of_k(row):
    """(ADE, FDE) of an eval row's best-of-K, per pedestrian."""
    return row["ade_per_pedestrian"], row["fde_per_pedestrian"]


def single_forecast(row):
    """(ADE, FDE) of an eval row's default single forecast (mixture-mean; `eval --single all`)."""
    s = row["single_forecasts"]["mixture-mean"]
    return s["ade"], s["fde"]
