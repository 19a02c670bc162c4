from http import HTTPStatus
from io import BytesIO
from typing import Any, cast

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.job_status import JobStatus
from ...models.problem import Problem
from ...models.rate_limited_problem import RateLimitedProblem
from ...models.render_form import RenderForm
from ...models.unavailable_problem import UnavailableProblem
from ...models.unsupported_format_problem import UnsupportedFormatProblem
from ...models.validation_problem import ValidationProblem
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    *,
    body: RenderForm,
    prefer: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(prefer, Unset):
        headers["prefer"] = prefer

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/render",
    }

    _kwargs["files"] = body.to_multipart()

    headers["Content-Type"] = "multipart/form-data; boundary=+++"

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
    | UnsupportedFormatProblem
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

    if response.status_code == 406:
        response_406 = Problem.from_dict(response.json())

        return response_406

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 415:
        response_415 = UnsupportedFormatProblem.from_dict(response.json())

        return response_415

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
    | UnsupportedFormatProblem
    | ValidationProblem
]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: RenderForm,
    prefer: None | str | Unset = UNSET,
) -> Response[
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | UnsupportedFormatProblem
    | ValidationProblem
]:
    """Render an uploaded mesh

     Upload a mesh with its params and get the image (PNG or SVG: `output.format`, else
    the Accept header). For repeated renders of one mesh, upload it once with
    `POST /v1/meshes`. With `Prefer: respond-async`: 202 and a job to poll.

    Args:
        prefer (None | str | Unset): `respond-async` (RFC 7240): answer 202 at once with a job
            (`Location: /v1/jobs/{id}`) instead of the image.
        body (RenderForm):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | File | JobStatus | Problem | RateLimitedProblem | UnavailableProblem | UnsupportedFormatProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        body=body,
        prefer=prefer,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    body: RenderForm,
    prefer: None | str | Unset = UNSET,
) -> (
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | UnsupportedFormatProblem
    | ValidationProblem
    | None
):
    """Render an uploaded mesh

     Upload a mesh with its params and get the image (PNG or SVG: `output.format`, else
    the Accept header). For repeated renders of one mesh, upload it once with
    `POST /v1/meshes`. With `Prefer: respond-async`: 202 and a job to poll.

    Args:
        prefer (None | str | Unset): `respond-async` (RFC 7240): answer 202 at once with a job
            (`Location: /v1/jobs/{id}`) instead of the image.
        body (RenderForm):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | File | JobStatus | Problem | RateLimitedProblem | UnavailableProblem | UnsupportedFormatProblem | ValidationProblem
    """

    return sync_detailed(
        client=client,
        body=body,
        prefer=prefer,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: RenderForm,
    prefer: None | str | Unset = UNSET,
) -> Response[
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | UnsupportedFormatProblem
    | ValidationProblem
]:
    """Render an uploaded mesh

     Upload a mesh with its params and get the image (PNG or SVG: `output.format`, else
    the Accept header). For repeated renders of one mesh, upload it once with
    `POST /v1/meshes`. With `Prefer: respond-async`: 202 and a job to poll.

    Args:
        prefer (None | str | Unset): `respond-async` (RFC 7240): answer 202 at once with a job
            (`Location: /v1/jobs/{id}`) instead of the image.
        body (RenderForm):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | File | JobStatus | Problem | RateLimitedProblem | UnavailableProblem | UnsupportedFormatProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        body=body,
        prefer=prefer,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: RenderForm,
    prefer: None | str | Unset = UNSET,
) -> (
    Any
    | File
    | JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | UnsupportedFormatProblem
    | ValidationProblem
    | None
):
    """Render an uploaded mesh

     Upload a mesh with its params and get the image (PNG or SVG: `output.format`, else
    the Accept header). For repeated renders of one mesh, upload it once with
    `POST /v1/meshes`. With `Prefer: respond-async`: 202 and a job to poll.

    Args:
        prefer (None | str | Unset): `respond-async` (RFC 7240): answer 202 at once with a job
            (`Location: /v1/jobs/{id}`) instead of the image.
        body (RenderForm):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | File | JobStatus | Problem | RateLimitedProblem | UnavailableProblem | UnsupportedFormatProblem | ValidationProblem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
            prefer=prefer,
        )
    ).parsed
