"""The FMI 3.0 model descriptions (issue 15, first part): the checked-in
modelDescription-fmi3.xml of both FMUs, generated from the same variable
tables as the FMI 2.0 ones (crates/fmi3/src/xml.rs; the packer's drift test
keeps the files current). Checked against the FMI 3.0 schema that fmpy ships
(an independent checker of the XML), by fmpy's own model-description rules,
and against the FMI 2.0 description: the same interface, variable by
variable, plus the independent variable FMI 3.0 requires."""

import re
from pathlib import Path

import fmpy
import lxml.etree as ET
import pytest
from fmpy.model_description import read_model_description
from fmpy.validation import validate_model_description

import helpers

DESCRIPTIONS = {
    "Tether": helpers.REPO / "modelDescription",
    "ReelController": helpers.REPO / "crates" / "reel-controller" / "modelDescription",
}
SCHEMA = Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3ModelDescription.xsd"


@pytest.mark.parametrize("name", DESCRIPTIONS)
def test_fmi3_description_is_valid_against_the_schema_and_fmpy_rules(name, record):
    path = DESCRIPTIONS[name] / "modelDescription-fmi3.xml"
    schema = ET.XMLSchema(file=str(SCHEMA))
    valid = schema.validate(ET.parse(str(path)))
    assert valid, [f"{e.line}: {e.message}" for e in schema.error_log]
    md = read_model_description(str(path), validate=True)
    problems = validate_model_description(md, validate_variable_names=True, validate_model_structure=True)
    record(f"{name} FMI 3.0 description: variables, outputs, problems",
           f"{len(md.modelVariables)}, {len(md.outputs)}, {len(problems)}")
    assert md.fmiVersion == "3.0" and md.coSimulation.modelIdentifier == name
    assert problems == []


@pytest.mark.parametrize("name", DESCRIPTIONS)
def test_fmi3_description_has_the_fmi2_interface(name):
    """Every FMI 2.0 scalar is in the FMI 3.0 description with the same
    value reference, causality, variability, type, unit and start (the
    ledger's promise holds across versions), except the numbered scalars
    (`tension.profile[3]`): FMI 3.0 holds each family as one array of the
    same name, type, unit and causality, whose length is a structural
    parameter starting at the family's size. Besides those, FMI 3.0 adds
    only `time` (independent, value reference 0, which no FMI 2.0
    variable uses) and the structural parameters."""
    v2 = read_model_description(str(DESCRIPTIONS[name] / "modelDescription.xml"))
    v3 = read_model_description(str(DESCRIPTIONS[name] / "modelDescription-fmi3.xml"))
    types = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String",
             "Enumeration": "Enumeration"}

    def key(v, fmi2):
        kind = types[v.type] if fmi2 else v.type
        return (v.valueReference, v.causality, v.variability, kind, v.unit, v.start, v.declaredType
                and v.declaredType.name)

    by_name3 = {v.name: v for v in v3.modelVariables}
    families = {}
    for v in v2.modelVariables:
        m = re.fullmatch(r"(.+)\[(\d+)\]", v.name)
        if m:
            families.setdefault(m.group(1), []).append((int(m.group(2)), v))
            assert v.name not in by_name3, v.name
            continue
        assert v.name in by_name3, v.name
        assert key(v, True) == key(by_name3[v.name], False), v.name
    for base, members in families.items():
        array = by_name3[base]
        assert [k for k, _ in members] == list(range(1, len(members) + 1)), base
        first = members[0][1]
        assert (types[first.type], first.unit, first.causality) == (array.type, array.unit, array.causality), base
        assert len(array.dimensions) == 1, base
        size = array.dimensions[0].variable
        assert size.causality == "structuralParameter" and size.type == "UInt64", base
        assert int(size.start) == len(members), base
        assert array.valueReference not in {v.valueReference for v in v2.modelVariables}
    arrays = set(families)
    structural = {v.name for v in v3.modelVariables if v.causality == "structuralParameter"}
    extra = [v for v in v3.modelVariables
             if v.name not in {u.name for u in v2.modelVariables} | arrays | structural]
    assert [(v.name, v.valueReference, v.causality) for v in extra] == [("time", 0, "independent")]
    assert 0 not in {v.valueReference for v in v2.modelVariables}
    scalar_outputs = [v.variable.name for v in v2.outputs if v.variable.name.split("[")[0] not in arrays]
    fmi3_outputs = [v.variable.name for v in v3.outputs if v.variable.name not in arrays]
    assert fmi3_outputs == scalar_outputs
    assert {v.variable.name for v in v3.outputs} >= arrays
    if name == "Tether":
        assert structural == {"profile.points", "modes.count"}
        assert sorted(arrays) == ["modes.damping", "modes.kind", "modes.order", "modes.period",
                                  "shape.alongTrack", "shape.normal", "shape.radial", "tension.profile"]
