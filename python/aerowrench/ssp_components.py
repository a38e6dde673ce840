"""The components of an SSP system that load a design: those whose FMU's modelDescription.xml
declares a String parameter named `design`."""

import io
import xml.etree.ElementTree as ET
import zipfile

SSD_NAMESPACE = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"


class SystemFileError(ValueError):
    pass


def _components(ssd_text):
    root = ET.fromstring(ssd_text)
    return [(c.get("name"), c.get("source")) for c in root.iter(f"{SSD_NAMESPACE}Component")]


def _has_design_parameter(model_description_text):
    root = ET.fromstring(model_description_text)
    for v in root.iter("ScalarVariable"):
        if (
            v.get("name") == "design"
            and v.get("causality") == "parameter"
            and v.find("String") is not None
        ):
            return True
    return False


def design_components(system_bytes, label):
    """Names of the components of the .ssp archive `system_bytes` that have a `design` parameter.
    `label` names the file in errors."""
    try:
        with zipfile.ZipFile(io.BytesIO(system_bytes)) as ssp:
            names = []
            for name, source in _components(ssp.read("SystemStructure.ssd")):
                with zipfile.ZipFile(io.BytesIO(ssp.read(source))) as fmu:
                    if _has_design_parameter(fmu.read("modelDescription.xml")):
                        names.append(name)
            return names
    except (zipfile.BadZipFile, KeyError, ET.ParseError, TypeError) as e:
        raise SystemFileError(f"{label}: not an SSP archive with its FMUs inside ({e})") from None
