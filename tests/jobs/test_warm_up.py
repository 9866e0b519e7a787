"""Each server process prepares the search as it starts: gallery read and models trained before the first search.

A real `serve` process with two workers (`--workers 2`): the log must show, for each worker process,
the gallery read and witness_model trained without any search having been sent; the first search then
answers from the warm caches (no further gallery read or training is logged for it).
"""

from __future__ import annotations

import re

import httpx
import pytest

from tests.jobs.conftest import wait_for

pytestmark = pytest.mark.slow


def test_every_server_process_warms_up_before_the_first_search(deployment):
    deployment.start("serve", "--port", str(deployment.port), "--workers", "2", log="serve.log",
                     EYEWITNESS_WARM_UP="true")
    log = deployment.tmp / "serve.log"

    def warmed() -> list[str]:
        text = log.read_text()
        pids = set(re.findall(r"\[(\d+)\] .*witness_model trained on", text))
        return sorted(pids) if len(pids) == 2 else []

    wait_for(warmed, timeout=90, interval=0.5, what="both worker processes to train witness_model")
    before = log.read_text()
    assert len(re.findall(r"gallery (loaded|merged)", before)) == 2, before[-3000:]
    headers = deployment.token("officer")
    for _ in range(6):  # the kernel hands connections to either process
        with httpx.Client(base_url=deployment.base, headers=headers, timeout=30) as client:
            r = client.post("/api/search", json={"description": {"gender": "M", "face_type": 3},
                                                 "method": "witness_model"})
            assert r.status_code == 200, r.text
    after = log.read_text()[len(before):]
    assert "gallery loaded" not in after and "trained on" not in after, after[-3000:]
