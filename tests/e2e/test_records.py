"""Analysts' and admins' screens: CSV import with its per-row report, records, roles, the audit trail."""

from __future__ import annotations

import re

from playwright.sync_api import Page, expect

from tests.e2e.support import ROOT, Server, screenshot, sign_in, unique


def test_csv_import_reports_each_bad_row_and_imports_nothing(page: Page, server: Server) -> None:
    sign_in(page, "analyst")
    page.get_by_role("link", name="Records").click()
    page.get_by_role("button", name="Import CSV").click()
    good, bad = unique("csv-good"), unique("csv-bad")
    header = "external_id,gender,age,height_cm,face_type,face_tone,eye_shape,eyebrow,lip,nose,special_mark"
    csv = f"{header}\n{good},M,41,180,2,3,1,2,3,4,1\n{bad},X,41,180,12,3,1,2,3,4,1\n"
    page.get_by_label("or paste the CSV text").fill(csv)
    page.get_by_role("button", name="Import", exact=True).click()

    alert = page.get_by_role("alert")
    expect(alert).to_contain_text("Nothing was imported")
    report = page.locator("table.problems")
    expect(report).to_be_visible()
    rows = report.locator("tbody tr")
    expect(rows).to_have_count(2)  # gender X and face type 12, both on data row 2
    for row in rows.all():
        expect(row.locator("td").nth(0)).to_have_text("2")
        expect(row.locator("td").nth(1)).to_have_text("3")  # line 3 of the file (after the header)
    expect(report.locator("tbody tr", has_text="face_type")).to_contain_text("12")
    expect(report.locator("tbody tr", has_text="gender")).to_contain_text("X")
    screenshot(page, "records-import-report")

    status, body = server.api("GET", f"/api/persons?search={good}", token=server.token("analyst"))
    assert status == 200 and body["total"] == 0  # type: ignore[index]  (all or nothing)

    page.get_by_label("or paste the CSV text").fill(csv.replace(",X,41,180,12,", ",F,41,180,7,"))
    page.get_by_role("button", name="Import", exact=True).click()
    expect(page.get_by_role("status").filter(has_text="Imported 2 rows")).to_be_visible()
    expect(page.locator("table.problems")).to_have_count(0)

    page.get_by_label("External id contains").fill(bad)
    page.get_by_role("button", name="Filter", exact=True).click()
    table = page.locator("table.records tbody")
    expect(table.locator("tr")).to_have_count(1)
    expect(table).to_contain_text("Inverted triangle (7)")
    expect(page.get_by_role("link", name="Export CSV")).to_have_attribute("href", "/api/persons/export")


def test_analyst_edits_a_record_and_sees_its_history(page: Page, server: Server) -> None:
    external_id = unique("edit")
    token = server.token("analyst")
    status, person = server.api("POST", "/api/persons", {"external_id": external_id, "gender": "M", "age": 30,
                                                           "height_cm": 175, "nose": 2}, token=token)
    assert status == 201, person
    sign_in(page, "analyst")
    page.goto("/records")
    page.get_by_label("External id contains").fill(external_id)
    page.get_by_role("button", name="Filter", exact=True).click()
    # The record is opened on its own page from the table (issue 19 item 4), and edited there.
    page.locator("table.records").get_by_role("link", name=external_id).click()
    expect(page.get_by_role("heading", level=1)).to_have_text(f"Record {external_id}")
    page.get_by_role("button", name="Edit", exact=True).click()
    form = page.get_by_role("form", name=f"Edit record {external_id}")
    form.get_by_label("Nose").select_option(label="6: Big")
    form.get_by_label("Reason for the change").fill("witness photo reviewed")
    form.get_by_role("button", name="Save").click()
    expect(page.locator(".record-attributes")).to_contain_text("Big (6)")
    history = page.locator("ol.history")
    expect(history.locator("li")).to_have_count(2)
    expect(history).to_contain_text("witness photo reviewed")
    status, stored = server.api("GET", f"/api/persons/{person['id']}", token=token)  # type: ignore[index]
    assert stored["nose"] == 6 and stored["version"] == 2  # type: ignore[index]


def test_officer_sees_no_admin_screens_and_a_forbidden_page_says_why(page: Page, server: Server) -> None:
    sign_in(page, "officer")
    nav = page.get_by_role("navigation", name="Main")
    expect(nav.get_by_role("link", name="Cases")).to_be_visible()
    for hidden in ("Training views", "Audit trail", "Accounts"):
        expect(nav.get_by_role("link", name=hidden)).to_have_count(0)
    page.goto("/records")
    expect(page.get_by_role("button", name="Import CSV")).to_have_count(0)
    page.goto("/audit")
    expect(page.get_by_role("alert")).to_contain_text("admin")


def test_admin_filters_the_audit_trail(page: Page, server: Server) -> None:
    sign_in(page, "admin")
    page.get_by_role("navigation", name="Main").get_by_role("link", name="Audit trail").click()
    expect(page.locator("table.audit tbody tr").first).to_be_visible()
    # Issue 19 item 8: the filters are choices (action type, user, outcome, dates), not free text.
    page.get_by_label("Action").select_option("auth.login")
    page.get_by_label("User", exact=True).select_option("admin")
    page.get_by_role("button", name="Filter", exact=True).click()
    actions = page.locator("table.audit tbody td:nth-child(3)")
    expect(actions.filter(has_not_text="Sign-in")).to_have_count(0)  # waits for the filtered page
    expect(actions.first).to_have_text("Sign-in")
    expect(page.locator("table.audit tbody td:nth-child(2)").filter(has_not_text="admin")).to_have_count(0)
    # Readable rows: one line each, no raw JSON.
    page.get_by_label("Action").select_option("")
    page.get_by_label("User", exact=True).select_option("")
    page.get_by_role("button", name="Filter", exact=True).click()
    expect(page.locator("table.audit tbody tr").first).to_be_visible()
    details = page.locator("table.audit td.detail").all_inner_texts()
    assert details and not any("{" in d or '"' in d for d in details), details
    heights = page.eval_on_selector_all("table.audit tbody tr",
                                        "rows => rows.map(r => r.getBoundingClientRect().height)")
    assert max(heights) < 80, heights
    page.get_by_role("button", name="Check the hash chain").click()
    expect(page.get_by_text("The chain is intact")).to_be_visible()
    screenshot(page, "audit-trail")


def test_training_views_import_and_list(page: Page, server: Server) -> None:
    sign_in(page, "analyst")
    page.goto("/views")
    page.get_by_role("button", name="Import CSV").click()
    witness = unique("w")
    columns = "person_external_id,gender,age,height_cm,face_type,face_tone,eye_shape,eyebrow,lip,nose,special_mark,condition,witness"
    page.get_by_label("or paste the CSV text").fill(
        f"{columns}\nthesis-S1,F,30,160,1,3,,3,2,5,1,forensic,{witness}\nthesis-S2,F,27,171,6,4,3,1,2,5,1,viewed,{witness}\n")
    page.get_by_role("button", name="Import", exact=True).click()
    expect(page.get_by_role("status").filter(has_text="Imported 2 rows")).to_be_visible()
    page.get_by_label("Person (external id)").fill("thesis-S1")
    page.get_by_role("button", name="Filter", exact=True).click()
    row = page.locator("tbody tr", has_text=witness)
    expect(row).to_have_count(1)
    expect(row).to_contain_text("forensic")
    expect(row.locator("td").nth(6)).to_have_text("unknown")  # the empty eye_shape cell (after witness, condition)


def test_wrong_password_says_so_and_sign_out_ends_the_session(page: Page, server: Server) -> None:
    page.goto("/")
    page.get_by_label("Username").fill("officer")
    page.get_by_label("Password").fill("not the password")
    page.get_by_role("button", name="Sign in").click()
    expect(page.get_by_role("alert")).to_contain_text("Could not sign in")
    sign_in(page, "officer")
    page.get_by_role("button", name="Sign out").click()
    expect(page.get_by_role("button", name="Sign in")).to_be_visible()
    assert page.request.get("/api/auth/me").status == 401


def test_the_audit_filter_offers_every_action_the_service_writes() -> None:
    """The console's action-type choices (AuditPage.tsx) against the actions app/ records."""
    pattern = re.compile(r'"((?:auth|account|case|statement|search|person|view|sketch|face|liveness)\.[a-z_]+)"')
    written = {m for path in (ROOT / "app").rglob("*.py") for m in pattern.findall(path.read_text())}
    console = (ROOT / "frontend/src/pages/AuditPage.tsx").read_text()
    offered = set(re.findall(r'\["([a-z_]+\.[a-z_]+)", "', console))
    missing = sorted(written - offered)
    assert written and not missing, f"actions missing from the audit filter: {missing}"
