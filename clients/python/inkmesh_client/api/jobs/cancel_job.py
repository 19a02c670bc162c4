from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.job_status import JobStatus
from ...models.problem import Problem
from ...models.rate_limited_problem import RateLimitedProblem
from ...models.unavailable_problem import UnavailableProblem
from ...models.validation_problem import ValidationProblem
from ...types import Response


def _get_kwargs(
    job_id: str,
) -> dict[str, Any]:

    _kwargs: dict[str, Any] = {
        "method": "delete",
        "url": "/v1/jobs/{job_id}".format(
            job_id=quote(str(job_id), safe=""),
        ),
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> (
    JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | ValidationProblem
    | None
):
    if response.status_code == 200:
        response_200 = JobStatus.from_dict(response.json())

        return response_200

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

    if response.status_code == 503:
        response_503 = UnavailableProblem.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[
    JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem
]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
) -> Response[
    JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem
]:
    """Cancel a render job

     A queued job is withdrawn, a running one stops after its current view; either is then
    `cancelled`. A finished job is left as it is.

    Args:
        job_id (str): The id in the 202's Location.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
) -> (
    JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | ValidationProblem
    | None
):
    """Cancel a render job

     A queued job is withdrawn, a running one stops after its current view; either is then
    `cancelled`. A finished job is left as it is.

    Args:
        job_id (str): The id in the 202's Location.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem
    """

    return sync_detailed(
        job_id=job_id,
        client=client,
    ).parsed


async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
) -> Response[
    JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem
]:
    """Cancel a render job

     A queued job is withdrawn, a running one stops after its current view; either is then
    `cancelled`. A finished job is left as it is.

    Args:
        job_id (str): The id in the 202's Location.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
) -> (
    JobStatus
    | Problem
    | RateLimitedProblem
    | UnavailableProblem
    | ValidationProblem
    | None
):
    """Cancel a render job

     A queued job is withdrawn, a running one stops after its current view; either is then
    `cancelled`. A finished job is left as it is.

    Args:
        job_id (str): The id in the 202's Location.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobStatus | Problem | RateLimitedProblem | UnavailableProblem | ValidationProblem
    """

    return (
        await asyncio_detailed(
            job_id=job_id,
            client=client,
        )
    ).parsed
