"""Every rejection is a 4xx with a one-sentence `detail` (CONTRACT.md "Errors")."""

from __future__ import annotations

from fastapi import FastAPI, HTTPException, Request, status
from fastapi.exception_handlers import http_exception_handler
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response
from starlette.exceptions import HTTPException as StarletteHTTPException

from backend.authority import ControlRefused
from backend.plan_pool import PlannersUnavailable
from backend.services import SimUnavailable, VesselSideUnavailable


def sentence_for(error: dict) -> str:
    """One sentence from pydantic's first error: where the problem is and what is expected."""
    # Union members appear in `loc` as tags such as 'constrained-float' or "literal['max']": not fields.
    loc = [
        str(part)
        for part in error.get("loc", ())
        if part not in ("body", "query", "path") and (isinstance(part, int) or str(part).isidentifier())
    ]
    where = ".".join(loc) or "the request body"
    message = error.get("msg", "is invalid").removeprefix("Value error, ")
    if error.get("type") == "finite_number":
        message = "must be a finite number, not NaN or infinity"
    elif error.get("type") == "extra_forbidden":
        message = "is not a known field; remove it"
    elif error.get("type") == "missing":
        message = "is required"
    else:
        message = message[0].lower() + message[1:] if message else "is invalid"
    return f"Invalid {where}: {message}."


UNPARSABLE = "There was an error parsing the body"
"""FastAPI's 400 detail for a body it cannot decode (not UTF-8, for one)."""
NOT_JSON = "The request body is not JSON text in UTF-8; send a JSON object."


def install(app: FastAPI) -> None:
    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> Response:
        if exc.status_code == status.HTTP_400_BAD_REQUEST and exc.detail == UNPARSABLE:
            exc = HTTPException(status.HTTP_400_BAD_REQUEST, NOT_JSON)
        return await http_exception_handler(request, exc)

    @app.exception_handler(RequestValidationError)
    async def _validation(_request: Request, exc: RequestValidationError) -> JSONResponse:
        errors = exc.errors()
        detail = sentence_for(errors[0]) if errors else "The request is invalid."
        return JSONResponse({"detail": detail}, status_code=status.HTTP_422_UNPROCESSABLE_CONTENT)

    @app.exception_handler(SimUnavailable)
    @app.exception_handler(VesselSideUnavailable)
    async def _vessel_side_unavailable(_request: Request, exc: Exception) -> JSONResponse:
        return JSONResponse({"detail": str(exc)}, status_code=status.HTTP_503_SERVICE_UNAVAILABLE)

    @app.exception_handler(ControlRefused)
    async def _control_refused(_request: Request, exc: ControlRefused) -> JSONResponse:
        return JSONResponse({"detail": str(exc)}, status_code=status.HTTP_409_CONFLICT)

    @app.exception_handler(PlannersUnavailable)
    async def _planners_unavailable(_request: Request, exc: PlannersUnavailable) -> JSONResponse:
        return JSONResponse(
            {"detail": str(exc)},
            status_code=status.HTTP_503_SERVICE_UNAVAILABLE,
            headers={"Retry-After": str(exc.retry_after_s)},
        )
