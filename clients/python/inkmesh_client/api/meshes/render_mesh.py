from http import HTTPStatus
from io import BytesIO
from typing import Any, cast
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.job_status import JobStatus
from ...models.problem import Problem
from ...models.rate_limited_problem import RateLimitedProblem
from ...models.render_request import RenderRequest
from ...models.unavailable_problem import UnavailableProblem
from ...models.validation_problem import ValidationProblem
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    mesh_id: str,
    *,
    body: None | RenderRequest | Unset = UNSET,
    prefer: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(prefer, Unset):
        headers["prefer"] = prefer

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/meshes/{mesh_id}/render".format(
            mesh_id=quote(str(mesh_id), safe=""),
        ),
    }

    if isinstance(body, RenderRequest):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> (
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | ValidationProblem
    | None
):
    if response.status_code == 200:
        response_200 = File(payload=BytesIO(response.content))

        return response_200

    if response.status_code == 202:
        response_202 = JobStatus.from_dict(response.json())

        return response_202

    if response.status_code == 304:
        response_304 = cast(Any, None)
        return response_304

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 406:
        response_406 = Problem.from_dict(response.json())

        return response_406

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 422:
        response_422 = ValidationProblem.from_dict(response.json())

        return response_422

    if response.status_code == 429:
        response_429 = RateLimitedProblem.from_dict(response.json())

        return response_429

    if response.status_code == 500:
        response_500 = Problem.from_dict(response.json())

        return response_500

    if response.status_code == 503:
        response_503 = UnavailableProblem.from_dict(response.json())

        return response_503

    if response.status_code == 504:
        response_504 = Problem.from_dict(response.json())

        return response_504

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | ValidationProblem
]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    mesh_id: str,
    *,
    client: AuthenticatedClient | Client,
    body: None | RenderRequest | Unset = UNSET,
    prefer: None | str | Unset = UNSET,
) -> Response[
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | ValidationProblem
]:
    """Render a stored mesh

     Render a mesh uploaded with POST /v1/meshes; the body is a RenderRequest (JSON),
    absent for all defaults. The worker that already holds the mesh is preferred. With
    `Prefer: respond-async`: 202 and a job to poll.

    Args:
        mesh_id (str): The id POST /v1/meshes returned.
        prefer (None | str | Unset): `respond-async` (RFC 7240): answer 202 at once with a job
            (`Location: /v1/jobs/{id}`) instead of the image.
        body (None | RenderRequest | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | File | JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        mesh_id=mesh_id,
        body=body,
        prefer=prefer,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    mesh_id: str,
    *,
    client: AuthenticatedClient | Client,
    body: None | RenderRequest | Unset = UNSET,
    prefer: None | str | Unset = UNSET,
) -> (
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | ValidationProblem
    | None
):
    """Render a stored mesh

     Render a mesh uploaded with POST /v1/meshes; the body is a RenderRequest (JSON),
    absent for all defaults. The worker that already holds the mesh is preferred. With
    `Prefer: respond-async`: 202 and a job to poll.

    Args:
        mesh_id (str): The id POST /v1/meshes returned.
        prefer (None | str | Unset): `respond-async` (RFC 7240): answer 202 at once with a job
            (`Location: /v1/jobs/{id}`) instead of the image.
        body (None | RenderRequest | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | File | JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem
    """

    return sync_detailed(
        mesh_id=mesh_id,
        client=client,
        body=body,
        prefer=prefer,
    ).parsed


async def asyncio_detailed(
    mesh_id: str,
    *,
    client: AuthenticatedClient | Client,
    body: None | RenderRequest | Unset = UNSET,
    prefer: None | str | Unset = UNSET,
) -> Response[
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | ValidationProblem
]:
    """Render a stored mesh

     Render a mesh uploaded with POST /v1/meshes; the body is a RenderRequest (JSON),
    absent for all defaults. The worker that already holds the mesh is preferred. With
    `Prefer: respond-async`: 202 and a job to poll.

    Args:
        mesh_id (str): The id POST /v1/meshes returned.
        prefer (None | str | Unset): `respond-async` (RFC 7240): answer 202 at once with a job
            (`Location: /v1/jobs/{id}`) instead of the image.
        body (None | RenderRequest | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | File | JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        mesh_id=mesh_id,
        body=body,
        prefer=prefer,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    mesh_id: str,
    *,
    client: AuthenticatedClient | Client,
    body: None | RenderRequest | Unset = UNSET,
    prefer: None | str | Unset = UNSET,
) -> (
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | ValidationProblem
    | None
):
    """Render a stored mesh

     Render a mesh uploaded with POST /v1/meshes; the body is a RenderRequest (JSON),
    absent for all defaults. The worker that already holds the mesh is preferred. With
    `Prefer: respond-async`: 202 and a job to poll.

    Args:
        mesh_id (str): The id POST /v1/meshes returned.
        prefer (None | str | Unset): `respond-async` (RFC 7240): answer 202 at once with a job
            (`Location: /v1/jobs/{id}`) instead of the image.
        body (None | RenderRequest | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | File | JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem
    """

    return (
        await asyncio_detailed(
            mesh_id=mesh_id,
            client=client,
            body=body,
            prefer=prefer,
        )
    ).parsed
