from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.rate_limited_problem import RateLimitedProblem
from ...models.validation_problem import ValidationProblem
from ...types import Response


def _get_kwargs(
    mesh_id: str,
) -> dict[str, Any]:

    _kwargs: dict[str, Any] = {
        "method": "delete",
        "url": "/v1/meshes/{mesh_id}".format(
            mesh_id=quote(str(mesh_id), safe=""),
        ),
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Any | Problem | RateLimitedProblem | ValidationProblem | None:
    if response.status_code == 204:
        response_204 = cast(Any, None)
        return response_204

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 422:
        response_422 = ValidationProblem.from_dict(response.json())

        return response_422

    if response.status_code == 429:
        response_429 = RateLimitedProblem.from_dict(response.json())

        return response_429

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[Any | Problem | RateLimitedProblem | ValidationProblem]:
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
) -> Response[Any | Problem | RateLimitedProblem | ValidationProblem]:
    """Delete a stored mesh

    Args:
        mesh_id (str): The id POST /v1/meshes returned.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | RateLimitedProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        mesh_id=mesh_id,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    mesh_id: str,
    *,
    client: AuthenticatedClient | Client,
) -> Any | Problem | RateLimitedProblem | ValidationProblem | None:
    """Delete a stored mesh

    Args:
        mesh_id (str): The id POST /v1/meshes returned.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | RateLimitedProblem | ValidationProblem
    """

    return sync_detailed(
        mesh_id=mesh_id,
        client=client,
    ).parsed


async def asyncio_detailed(
    mesh_id: str,
    *,
    client: AuthenticatedClient | Client,
) -> Response[Any | Problem | RateLimitedProblem | ValidationProblem]:
    """Delete a stored mesh

    Args:
        mesh_id (str): The id POST /v1/meshes returned.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem | RateLimitedProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        mesh_id=mesh_id,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    mesh_id: str,
    *,
    client: AuthenticatedClient | Client,
) -> Any | Problem | RateLimitedProblem | ValidationProblem | None:
    """Delete a stored mesh

    Args:
        mesh_id (str): The id POST /v1/meshes returned.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem | RateLimitedProblem | ValidationProblem
    """

    return (
        await asyncio_detailed(
            mesh_id=mesh_id,
            client=client,
        )
    ).parsed
