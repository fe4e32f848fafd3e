"""The report folder: files, a self-contained HTML embedding exactly the PNGs written, tables, determinism."""

import base64
import json
import re

from amapf_verify.report import InstanceArtifacts, comparable, write_report
from amapf_verify.report.render import jsonable, render_markdown

from report_helpers import report_model, small_instance, small_plan


def write(tmp_path, name="out"):
    report = report_model()
    inst, plan = small_instance(), small_plan()
    arts = {"two agents": InstanceArtifacts(inst, plans={"exact": plan}, traces={"exact": {"iterations": []}})}
    return report, write_report(report, arts, tmp_path / name)


def test_folder_contents(tmp_path):
    report, paths = write(tmp_path)
    out = paths["html"].parent
    names = {p.name for p in out.iterdir()}
    assert {"report.json", "report.md", "report.html", "lemmas.png", "cost.png", "instance-two_agents.png",
            "plan-two_agents.png", "artifacts"} <= names
    data = json.loads(paths["json"].read_text())
    assert data["certified"] is True
    assert [f["file"] for f in data["figures"]] == [p.name for p in paths["figures"]]
    assert data["instances"][0]["artifacts"]["plan_exact"] == "artifacts/two_agents/plan-exact.json"
    # the plan artifact reads back to the same plan, exactly
    from amapf_verify.model import load_plan

    again = load_plan(out / "artifacts/two_agents/plan-exact.json")
    assert again.to_json() == small_plan().to_json()


def test_html_is_self_contained_and_embeds_the_pngs(tmp_path):
    _, paths = write(tmp_path)
    html = paths["html"].read_text()
    srcs = re.findall(r'src="([^"]+)"', html)
    assert srcs and all(s.startswith("data:image/png;base64,") for s in srcs)
    assert "<link" not in html and "<script" not in html
    embedded = {base64.b64decode(s.split(",", 1)[1]) for s in srcs}
    assert embedded == {p.read_bytes() for p in paths["figures"]}
    for claim in ("Lemma 1", "Lemma 4", "Theorem 6"):
        assert re.search(rf"<td[^>]*>{claim}</td>", html)
    assert "CERTIFIED" in html


def test_markdown_tables(tmp_path):
    report, paths = write(tmp_path)
    md = paths["md"].read_text()
    assert md.startswith("# test — CERTIFIED")
    claim_lines = [ln for ln in md.splitlines() if re.match(r"\| (Lemma|Theorem) \d′? \|", ln)]
    assert len(claim_lines) == 12  # the paper's 10 claims, Lemma 5 and Theorem 6′
    row = next(ln for ln in md.splitlines() if ln.startswith("| two agents |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[1:5] == ["2", "1", "yes", "1/1/0"]
    assert cells[-1] == "yes"
    assert "![The lemma configurations at their tight points](lemmas.png)" in md


def test_not_certified_says_what_failed():
    r = report_model(certified=False, search={"status": "not available", "message": "amapf_verify.search is not "
                                                                                  "available (not built yet)"})
    md = render_markdown(r, [])
    assert "NOT CERTIFIED" in md.splitlines()[0]
    assert "**search**: not available — amapf_verify.search is not available" in md


def test_same_inputs_same_json(tmp_path):
    _, a = write(tmp_path, "a")
    _, b = write(tmp_path, "b")
    assert a["json"].read_bytes() == b["json"].read_bytes()
    assert [p.read_bytes() for p in a["figures"]] == [p.read_bytes() for p in b["figures"]]
    ra, rb = json.loads(a["json"].read_text()), json.loads(b["json"].read_text())
    rb["seconds"] = 99.0
    rb["instances"][0]["plans"]["exact"]["seconds"] = 12.0
    assert comparable(ra) == comparable(rb)
    rb["instances"][0]["certificate"]["min_agent_gap"]["exact"] = "7"
    assert comparable(ra) != comparable(rb)


def test_jsonable_writes_numbers_exactly():
    from gmpy2 import mpq

    from amapf_verify.numbers import get_kernel

    E = get_kernel("exact")
    out = jsonable({"p": (mpq(1, 3), E.sqrt(E.num(3))), "n": 2, "f": 0.5})
    assert out == {"p": ["1/3", "sqrt(3)"], "n": 2, "f": 0.5}
