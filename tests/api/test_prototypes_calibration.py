from __future__ import annotations

import xml.etree.ElementTree as ET

from tests.api_fixtures import person_payload

SVG_NS = "{http://www.w3.org/2000/svg}"


def test_every_prototype_is_listed_and_served_as_svg(client, officer):
    listed = client.get("/api/prototypes", headers=officer).json()
    counts = {}
    for item in listed:
        counts[item["attribute"]] = counts.get(item["attribute"], 0) + 1
    assert counts == {"face_type": 8, "face_tone": 6, "eye_shape": 8, "eyebrow": 5, "lip": 6, "nose": 9,
                      "special_mark": 13}
    response = client.get("/api/prototypes/nose/8.svg", headers=officer)
    assert response.status_code == 200 and response.headers["content-type"].startswith("image/svg+xml")
    root = ET.fromstring(response.text)
    assert "Sean Penn" in root.find(f"{SVG_NS}title").text


def test_unknown_prototype_is_404_naming_the_domain(client, officer):
    response = client.get("/api/prototypes/nose/10.svg", headers=officer)
    assert response.status_code == 404 and "9 (Wavy)" in response.json()["message"]
    assert client.get("/api/prototypes/gender/1.svg", headers=officer).status_code == 404
    assert client.get("/api/prototypes/nose/1.svg").status_code == 401


def test_composite_of_a_description_and_of_a_record(client, officer, analyst):
    response = client.post("/api/composite.svg", headers=officer, json={"face_type": 6, "nose": 4})
    assert response.status_code == 200 and "Diamond" in response.text
    assert client.post("/api/composite.svg", headers=officer, json={"lip": 9}).status_code == 422
    person = client.post("/api/persons", headers=analyst, json=person_payload("CMP-1")).json()
    drawn = client.get(f"/api/persons/{person['id']}/composite.svg", headers=officer)
    assert drawn.status_code == 200 and "CMP-1" in drawn.text


TABLE_4_3_1 = [  # (robot x', y', z') cm, (board x, y) cm — the thesis's Table 4.3.1
    ((13.43, -6.05, 31.73), (21, 10)), ((13.41, -7.11, 31.69), (22, 10)), ((13.26, -8.13, 31.73), (23, 10)),
    ((13.08, -9.11, 31.72), (24, 10)), ((13.16, -10.24, 31.67), (25, 10)), ((12.97, -17.02, 31.65), (32, 11)),
    ((13.19, -16.05, 31.65), (31, 11)), ((13.39, -15.28, 31.65), (30, 11)), ((13.49, -14.33, 31.64), (29, 11)),
    ((13.69, -13.33, 31.61), (28, 11)), ((15.95, -6.77, 31.39), (21, 12)), ((15.79, -7.76, 31.50), (22, 12)),
    ((15.55, -8.90, 31.54), (23, 12)), ((15.38, -9.80, 31.56), (24, 12)), ((15.26, -10.72, 31.57), (25, 12)),
    ((18.53, -7.13, 31.70), (21, 15)),
]


def test_calibration_methods_on_the_thesis_table(client, officer):
    names = {m["name"] for m in client.get("/api/calibration/methods", headers=officer).json()}
    assert {"four_point", "fundamental", "ann", "least_squares"} <= names
    pairs = [{"board": [bx / 100, by / 100, 0.0], "robot": [x / 100, y / 100, z / 100]}
             for (x, y, z), (bx, by) in TABLE_4_3_1]
    for method in ("four_point", "fundamental", "ann", "least_squares"):
        response = client.post("/api/calibration", headers=officer, json={"method": method, "pairs": pairs})
        assert response.status_code == 200, (method, response.text)
        body = response.json()
        assert body["method"] == method and len(body["matrix"]) == 4
        if method != "fundamental":  # the DLT estimate is projective: its last row need not be 0 0 0 1
            assert body["matrix"][3] == [0, 0, 0, 1]
        assert max(body["residuals"]["rmse"]) < 0.01  # under a centimetre on the thesis's own points
        assert len(body["loo_mean_abs"]) == 3


def test_calibration_bad_input_is_422(client, officer):
    collinear = [{"board": [i / 100, 0, 0], "robot": [i / 100, 0, 0]} for i in range(6)]
    response = client.post("/api/calibration", headers=officer, json={"method": "least_squares", "pairs": collinear})
    assert response.status_code == 422 and "collinear" in response.json()["message"]
    response = client.post("/api/calibration", headers=officer, json={"method": "magic", "pairs": collinear})
    assert response.status_code == 422 and "four_point" in response.json()["message"]
