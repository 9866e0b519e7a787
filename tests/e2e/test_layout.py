"""Issue 19 item 8: the pages fit the screens officers use (1366 x 900 and a 390 px phone)."""

from __future__ import annotations

import pytest
from playwright.sync_api import Page, expect

from tests.e2e.support import Server, screenshot, sign_in

WIDE = {"width": 1366, "height": 900}


def page_width(page: Page) -> int:
    return page.evaluate("() => document.documentElement.scrollWidth")


def table_fits(page: Page, selector: str) -> bool:
    """The table's frame does not scroll sideways: every column, the last one too, is on screen."""
    return page.evaluate("""(sel) => { const t = document.querySelector(sel); const w = t.closest('.table-wrap');
        const r = t.getBoundingClientRect(); return w.scrollWidth <= w.clientWidth + 1 && r.right <= innerWidth; }""",
                         selector)


@pytest.mark.parametrize("path,table,heading", [
    ("/views", "main table", "Training views"),
    ("/records", "table.records", "Records"),
    ("/audit", "table.audit", "Audit trail"),
])
def test_list_pages_fit_1366(page: Page, server: Server, path: str, table: str, heading: str) -> None:
    sign_in(page, "admin" if path == "/audit" else "analyst")
    page.set_viewport_size(WIDE)
    page.goto(path)
    expect(page.get_by_role("heading", level=1)).to_have_text(heading)
    expect(page.locator(f"{table} tbody tr").first).to_be_visible()
    screenshot(page, f"layout{path.replace('/', '-')}-1366")
    assert page_width(page) <= WIDE["width"], page_width(page)
    assert table_fits(page, table), f"{path}: the table scrolls sideways at 1366 px"
