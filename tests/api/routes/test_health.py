from fastapi.testclient import TestClient

from backend.api.main import create_app
from backend.core.config import Settings


def test_health_needs_no_token(client):
    response = client.get("/api/v1/health")
    assert response.status_code == 200
    assert response.json() == {"status": "ok", "version": "0.1.0", "map": "brattora", "view_3d_port": None}


def test_health_says_where_the_3d_view_listens():
    # The settings alone answer it: the app is not started (no bus, no simulator, no viser).
    app = create_app(Settings(operator_token="o", observer_token="b", viser_port=8765))
    assert TestClient(app).get("/api/v1/health").json()["view_3d_port"] == 8765
