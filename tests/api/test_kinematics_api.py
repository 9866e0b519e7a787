from __future__ import annotations

import math


def test_fk_of_the_zero_pose_is_the_urdf_gripper_point(client, officer):
    response = client.post("/api/kinematics/fk", headers=officer, json={"angles": [[0, 0, 0, 0.0349066, 0]]})
    assert response.status_code == 200
    x, y, z = response.json()["positions"][0]
    # zero pose with RElbowRoll at its lower limit: the forearm turns 2 degrees about z at the elbow
    reach = 0.05595 + 0.05775
    assert math.isclose(x, 0.105 + reach * math.cos(0.0349066), abs_tol=1e-6)
    assert math.isclose(y, -0.098 - 0.015 + reach * math.sin(0.0349066), abs_tol=1e-6)
    assert math.isclose(z, 0.100 - 0.01213, abs_tol=1e-6)


def test_ik_round_trips_through_fk_and_flags_unreachable(client, officer):
    targets = [[0.15, -0.10, 0.0], [0.16, -0.08, 0.01], [1.0, 0.0, 0.0]]
    for solver in ("numeric", "closed_form"):
        body = client.post("/api/kinematics/ik", headers=officer, json={"points": targets, "solver": solver}).json()
        assert body["joint_names"] == ["RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw"]
        assert body["reachable"][2] is False and body["position_error"][2] > 0.5
        if solver == "numeric":
            assert body["reachable"][:2] == [True, True]
            positions = client.post("/api/kinematics/fk", headers=officer,
                                    json={"angles": body["angles"][:2]}).json()["positions"]
            for target, reached in zip(targets[:2], positions, strict=True):
                assert math.dist(target, reached) < 1e-4


def test_kinematics_bad_input(client, officer):
    assert client.post("/api/kinematics/ik", headers=officer, json={"points": [[0, 0]]}).status_code == 422
    assert client.post("/api/kinematics/ik", headers=officer, json={"points": [], "solver": "numeric"}).status_code == 422
    bad = client.post("/api/kinematics/ik", headers=officer, json={"points": [[0, 0, 0]], "solver": "magic"})
    assert bad.status_code == 422 and "closed_form" in bad.json()["message"]
    assert client.post("/api/kinematics/fk", headers=officer, json={"angles": [[0, 0, 0]]}).status_code == 422
