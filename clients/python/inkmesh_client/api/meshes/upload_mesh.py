from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.mesh_info import MeshInfo
from ...models.mesh_upload_form import MeshUploadForm
from ...models.problem import Problem
from ...models.rate_limited_problem import RateLimitedProblem
from ...models.unavailable_problem import UnavailableProblem
from ...models.unsupported_format_problem import UnsupportedFormatProblem
from ...models.validation_problem import ValidationProblem
from ...types import Response


def _get_kwargs(
    *,
    body: MeshUploadForm,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/meshes",
    }

    _kwargs["files"] = body.to_multipart()

    headers["Content-Type"] = "multipart/form-data; boundary=+++"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> (
    MeshInfo
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | UnsupportedFormatProblem
    | ValidationProblem
    | None
):
    if response.status_code == 200:
        response_200 = MeshInfo.from_dict(response.json())

        return response_200

    if response.status_code == 201:
        response_201 = MeshInfo.from_dict(response.json())

        return response_201

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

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
    MeshInfo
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
    body: MeshUploadForm,
) -> Response[
    MeshInfo
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | UnsupportedFormatProblem
    | ValidationProblem
]:
    """Upload a mesh

     Parse and store a mesh; its id is the sha256 of its format and bytes, so the same
    file always gets the same id, and a second upload is not parsed again.

    Args:
        body (MeshUploadForm):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[MeshInfo | Problem | RateLimitedProblem | UnavailableProblem | UnsupportedFormatProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    body: MeshUploadForm,
) -> (
    MeshInfo
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | UnsupportedFormatProblem
    | ValidationProblem
    | None
):
    """Upload a mesh

     Parse and store a mesh; its id is the sha256 of its format and bytes, so the same
    file always gets the same id, and a second upload is not parsed again.

    Args:
        body (MeshUploadForm):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        MeshInfo | Problem | RateLimitedProblem | UnavailableProblem | UnsupportedFormatProblem | ValidationProblem
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: MeshUploadForm,
) -> Response[
    MeshInfo
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | UnsupportedFormatProblem
    | ValidationProblem
]:
    """Upload a mesh

     Parse and store a mesh; its id is the sha256 of its format and bytes, so the same
    file always gets the same id, and a second upload is not parsed again.

    Args:
        body (MeshUploadForm):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[MeshInfo | Problem | RateLimitedProblem | UnavailableProblem | UnsupportedFormatProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: MeshUploadForm,
) -> (
    MeshInfo
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | UnsupportedFormatProblem
    | ValidationProblem
    | None
):
    """Upload a mesh

     Parse and store a mesh; its id is the sha256 of its format and bytes, so the same
    file always gets the same id, and a second upload is not parsed again.

    Args:
        body (MeshUploadForm):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        MeshInfo | Problem | RateLimitedProblem | UnavailableProblem | UnsupportedFormatProblem | ValidationProblem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
