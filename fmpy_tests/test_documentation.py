"""documentation/index.html inside each FMU: generated from the variable
table and docs/fmus.md (crates/fmu-checks/src/documentation.rs), so it names
every variable the model description declares, and its example runs."""
import html
import re
import zipfile
import xml.etree.ElementTree as ET

import pytest

from conftest import NAMES, fmu_path


@pytest.mark.parametrize("name", NAMES)
def test_documentation_names_every_variable_and_its_example_runs(name, tmp_path, monkeypatch):
    path = fmu_path(name)
    with zipfile.ZipFile(path) as z:
        page = z.read("documentation/index.html").decode()
        md = ET.fromstring(z.read("modelDescription.xml"))
    names = [v.get("name") for v in md.find("ModelVariables")]
    documented = set(re.findall(r"<tr><td>\d+</td><td><code>([^<]+)</code>", page))
    missing = [n for n in names if n != "time" and n not in documented]
    assert not missing, missing
    for section in ("Interface", "Units", "Model and assumptions",
                    "Communication-point semantics", "The FMI 2.0 variant",
                    "A minimal example (fmpy)"):
        assert f"<h2>{section}</h2>" in page, section
    # The FMI 2 variant carries the same page.
    with zipfile.ZipFile(fmu_path(name, 2)) as z:
        assert z.read("documentation/index.html").decode() == page
    code = html.unescape(re.search(r"<pre><code>(.*?)</code></pre>", page, re.S).group(1))
    assert f"'{name}.fmu'" in code
    # The example as a user runs it: beside the FMU.
    monkeypatch.chdir(tmp_path)
    (tmp_path / f"{name}.fmu").write_bytes(open(path, "rb").read())
    scope = {}
    exec(compile(code, "example", "exec"), scope)
    result = scope["result"]
    assert len(result) == 1001 and abs(result["time"][-1] - 1.0) < 1e-9
