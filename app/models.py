"""Every table, imported in one place for Alembic and the tests."""

from app.audit.models import AuditEvent
from app.auth.models import AuthToken, LoginBackoff, LoginLock, User
from app.cases.models import Case, Statement, StatementDraft
from app.db import Base
from app.faces.models import FaceEncoding, PhotoFace
from app.liveness.models import LivenessChallenge
from app.persons.models import DataVersion, Person, PersonPhoto, PersonVersion
from app.search.models import ModelVersion, SearchRun
from app.sketches.models import SketchFile, SketchJob
from app.views.models import TrainingView

__all__ = ["AuditEvent", "AuthToken", "Base", "Case", "DataVersion", "FaceEncoding", "LivenessChallenge", "LoginBackoff",
           "LoginLock", "ModelVersion", "Person", "PersonPhoto", "PersonVersion", "PhotoFace", "SearchRun", "SketchFile",
           "SketchJob", "Statement",
           "StatementDraft", "TrainingView", "User"]
