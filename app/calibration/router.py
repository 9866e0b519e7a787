from __future__ import annotations

from typing import Any, Literal

from fastapi import APIRouter
from pydantic import BaseModel, Field

from app.auth.deps import Officer
from app.calibration import METHODS, calibrate
from app.errors import InvalidInput, responses

router = APIRouter(prefix="/api/calibration", tags=["calibration"])

Vector3 = tuple[float, float, float]


class CalibrationPair(BaseModel):
    board: Vector3 = Field(description="point on the board, board frame, metres")
    robot: Vector3 = Field(description="the same point as the arm reached it, torso frame, metres")


class CalibrationIn(BaseModel):
    method: Literal[tuple(METHODS)]  # type: ignore[valid-type]
    pairs: list[CalibrationPair] = Field(min_length=1, max_length=10_000)


class ResidualsOut(BaseModel):
    mean_abs: Vector3
    rmse: Vector3
    max_abs: Vector3 | None = None


class CalibrationOut(BaseModel):
    method: str
    matrix: list[list[float]] = Field(description="4x4 homogeneous board -> torso transform")
    residuals: ResidualsOut
    loo_mean_abs: Vector3 | None = Field(description="leave-one-out mean absolute error per axis (metres); "
                                                     "null when too few pairs to refit without one")
    info: dict[str, Any] = {}


class MethodOut(BaseModel):
    name: str
    description: str


@router.get("/methods", response_model=list[MethodOut], operation_id="list_calibration_methods",
            responses=responses())
def list_methods(_: Officer) -> list[MethodOut]:
    return [MethodOut(name=name, description=text) for name, text in METHODS.items()]


@router.post("", response_model=CalibrationOut, operation_id="calibrate", responses=responses())
def run_calibration(body: CalibrationIn, _: Officer) -> CalibrationOut:
    """Board -> torso calibration by one of the thesis's methods (section 4.3), with residuals and LOO errors."""
    try:
        result = calibrate(body.method, [p.board for p in body.pairs], [p.robot for p in body.pairs])
    except ValueError as error:
        raise InvalidInput(f"pairs: {error}", {"field": "pairs"}) from None
    out = result.to_dict()
    info = {k: v for k, v in (result.info or {}).items() if isinstance(v, (str, int, float, bool, list))
            and k != "history"}
    return CalibrationOut(method=out["method"], matrix=out["matrix"], residuals=ResidualsOut(**out["residuals"]),
                          loo_mean_abs=out.get("loo_mean_abs"), info=info)
