"""Benchmark suites of `tools/fleet compare`: a YAML file of families, each a list of scenes.
Pure: text in, a Suite value (or a SuiteError naming file:line: field) out. Needs PyYAML (in
build/pyenv). The format is documented in docs/scenarios.md ("Benchmark suites")."""

import collections
import re

import yaml

# One scene of a family: `scene` is a built-in name or a file (relative to the suite file);
# `label` names it in the results (default: the scene name); seeded=False runs seed 1 only (a
# scene with nothing random gives the same lockstep run for every seed); neighbours=True turns the
# neighbour sensor on (fleet-sim --neighbours), track_moving=True makes it report the moving
# obstacles too (fleet-sim --track-moving).
SceneEntry = collections.namedtuple(
    "SceneEntry",
    "family label scene seeded max_time_s agents moving obstacle_speed_mps neighbours track_moving line")
Suite = collections.namedtuple("Suite", "name description seeds families")
Family = collections.namedtuple("Family", "name scenes")

LABEL_RE = re.compile(r"^[A-Za-z0-9_.-]+$")
SUITE_KEYS = {"name", "description", "seeds", "families"}
FAMILY_KEYS = {"name", "scenes"}
SCENE_KEYS = {"scene", "label", "seeded", "max_time_s", "agents", "moving", "obstacle_speed_mps",
              "neighbours", "track_moving"}
MAX_SEEDS = 1000


class SuiteError(ValueError):
    """file:line: field: message"""


class _Checker:
    def __init__(self, source):
        self.source = source

    def fail(self, node, field, message):
        line = node.start_mark.line + 1 if node is not None else 1
        raise SuiteError(f"{self.source}:{line}: {field}: {message}")

    def mapping(self, node, field, allowed):
        if not isinstance(node, yaml.MappingNode):
            self.fail(node, field, "expected a mapping")
        result = {}
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else None
            if key not in allowed:
                self.fail(key_node, f"{field}.{key}" if field else str(key),
                          f"unknown key (allowed: {', '.join(sorted(allowed))})")
            if key in result:
                self.fail(key_node, f"{field}.{key}" if field else key, "duplicate key")
            result[key] = value_node
        return result

    def sequence(self, node, field):
        if not isinstance(node, yaml.SequenceNode):
            self.fail(node, field, "expected a list")
        return node.value

    def text(self, node, field, pattern=None):
        if not isinstance(node, yaml.ScalarNode) or node.tag != "tag:yaml.org,2002:str":
            self.fail(node, field, "expected text")
        if pattern is not None and not pattern.match(node.value):
            self.fail(node, field, f"'{node.value}': use letters, digits, _ - .")
        return node.value

    def integer(self, node, field, minimum, maximum):
        if not isinstance(node, yaml.ScalarNode) or node.tag != "tag:yaml.org,2002:int":
            self.fail(node, field, f"expected an integer in [{minimum}, {maximum}]")
        value = int(node.value.replace("_", ""), 0)
        if not minimum <= value <= maximum:
            self.fail(node, field, f"{value} is outside [{minimum}, {maximum}]")
        return value

    def number(self, node, field, minimum_exclusive=None, minimum=None):
        if not isinstance(node, yaml.ScalarNode) or node.tag not in (
                "tag:yaml.org,2002:int", "tag:yaml.org,2002:float"):
            self.fail(node, field, "expected a number")
        try:
            value = float(node.value)
        except ValueError:
            self.fail(node, field, f"'{node.value}' is not a finite number")
        if value != value or value in (float("inf"), float("-inf")):
            self.fail(node, field, f"'{node.value}' is not a finite number")
        if minimum_exclusive is not None and not value > minimum_exclusive:
            self.fail(node, field, f"must be > {minimum_exclusive:g}, got {value:g}")
        if minimum is not None and value < minimum:
            self.fail(node, field, f"must be >= {minimum:g}, got {value:g}")
        return value

    def boolean(self, node, field):
        if not isinstance(node, yaml.ScalarNode) or node.tag != "tag:yaml.org,2002:bool":
            self.fail(node, field, "expected true or false")
        return node.value.lower() in ("true", "yes", "on")


def parse_suite(text, source):
    """The Suite in `text` (a suite file's contents; source names it in errors)."""
    check = _Checker(source)
    try:
        documents = list(yaml.compose_all(text, Loader=yaml.SafeLoader))
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        line = mark.line + 1 if mark is not None else 1
        problem = getattr(error, "problem", None) or str(error).splitlines()[0]
        raise SuiteError(f"{source}:{line}: (syntax): {problem}") from None
    if len(documents) != 1 or documents[0] is None:
        raise SuiteError(f"{source}:1: (top level): expected one YAML document with `families`")
    top = check.mapping(documents[0], "", SUITE_KEYS)
    if "families" not in top:
        check.fail(documents[0], "families", "missing (a list of {name, scenes})")
    name = check.text(top["name"], "name", LABEL_RE) if "name" in top else "suite"
    description = check.text(top["description"], "description") if "description" in top else ""
    seeds = check.integer(top["seeds"], "seeds", 1, MAX_SEEDS) if "seeds" in top else 10
    families = []
    family_names = set()
    for f_index, f_node in enumerate(check.sequence(top["families"], "families")):
        f_field = f"families[{f_index}]"
        family = check.mapping(f_node, f_field, FAMILY_KEYS)
        for required in ("name", "scenes"):
            if required not in family:
                check.fail(f_node, f"{f_field}.{required}", "missing")
        family_name = check.text(family["name"], f"{f_field}.name", LABEL_RE)
        if family_name in family_names:
            check.fail(family["name"], f"{f_field}.name", f"family '{family_name}' twice")
        family_names.add(family_name)
        scenes = []
        labels = set()
        scene_nodes = check.sequence(family["scenes"], f"{f_field}.scenes")
        if not scene_nodes:
            check.fail(family["scenes"], f"{f_field}.scenes", "a family needs at least one scene")
        for s_index, s_node in enumerate(scene_nodes):
            s_field = f"{f_field}.scenes[{s_index}]"
            if isinstance(s_node, yaml.ScalarNode):  # a bare scene name
                entry = {"scene": s_node}
            else:
                entry = check.mapping(s_node, s_field, SCENE_KEYS)
            if "scene" not in entry:
                check.fail(s_node, f"{s_field}.scene", "missing (a built-in name or a file)")
            scene = check.text(entry["scene"], f"{s_field}.scene")
            default_label = re.sub(r"\.ya?ml$", "", scene.rsplit("/", 1)[-1])
            label = (check.text(entry["label"], f"{s_field}.label", LABEL_RE)
                     if "label" in entry else default_label)
            if not LABEL_RE.match(label):
                check.fail(entry["scene"], f"{s_field}.label",
                           f"'{label}' cannot name results: give a label")
            if label in labels:
                check.fail(s_node, f"{s_field}.label",
                           f"scene '{label}' twice in family '{family_name}': give a label")
            labels.add(label)
            scenes.append(SceneEntry(
                family=family_name, label=label, scene=scene,
                seeded=check.boolean(entry["seeded"], f"{s_field}.seeded")
                if "seeded" in entry else True,
                max_time_s=check.number(entry["max_time_s"], f"{s_field}.max_time_s",
                                        minimum_exclusive=0.0)
                if "max_time_s" in entry else None,
                agents=check.integer(entry["agents"], f"{s_field}.agents", 1, 10000)
                if "agents" in entry else None,
                moving=check.integer(entry["moving"], f"{s_field}.moving", 0, 10000)
                if "moving" in entry else None,
                obstacle_speed_mps=check.number(entry["obstacle_speed_mps"],
                                                f"{s_field}.obstacle_speed_mps", minimum=0.0)
                if "obstacle_speed_mps" in entry else None,
                neighbours=check.boolean(entry["neighbours"], f"{s_field}.neighbours")
                if "neighbours" in entry else False,
                track_moving=check.boolean(entry["track_moving"], f"{s_field}.track_moving")
                if "track_moving" in entry else False,
                line=s_node.start_mark.line + 1))
        families.append(Family(family_name, scenes))
    if not families:
        check.fail(top["families"], "families", "a suite needs at least one family")
    return Suite(name, description, seeds, families)


def load_suite(path):
    """Parses a suite file; SuiteError for a bad one (OSError as a SuiteError too)."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise SuiteError(f"{path}: cannot read the suite: {error.strerror}") from None
    except UnicodeDecodeError:
        raise SuiteError(f"{path}:1: (file): not UTF-8 text") from None
    return parse_suite(text, str(path))
