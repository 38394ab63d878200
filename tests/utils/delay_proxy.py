"""A TCP proxy on loopback that holds what the server sends for `delay_s` before passing it on, as a
slow radio link between a console and its backend would: the browser tests point a page at it."""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Iterator
from contextlib import contextmanager

from tests.utils.network import free_port


class DelayProxy:
    def __init__(self, target_port: int):
        self.target_port = target_port
        self.port = free_port()
        self.delay_s = 0.0
        """Read at each chunk the server sends: changing it takes effect at once, in order."""

    async def _relay(self, client_reader: asyncio.StreamReader, client_writer: asyncio.StreamWriter) -> None:
        server_reader, server_writer = await asyncio.open_connection("127.0.0.1", self.target_port)
        held: asyncio.Queue[tuple[float, bytes]] = asyncio.Queue()
        loop = asyncio.get_running_loop()

        async def upstream() -> None:
            while data := await client_reader.read(65536):
                server_writer.write(data)
                await server_writer.drain()

        async def hold() -> None:
            while data := await server_reader.read(65536):
                held.put_nowait((loop.time() + self.delay_s, data))
            held.put_nowait((loop.time() + self.delay_s, b""))

        async def downstream() -> None:
            while True:
                due, data = await held.get()
                await asyncio.sleep(max(0.0, due - loop.time()))
                if not data:
                    return
                client_writer.write(data)
                await client_writer.drain()

        # Either side closing (or failing) ends the connection both ways.
        tasks = [asyncio.create_task(job()) for job in (upstream, hold, downstream)]
        await asyncio.wait(tasks, return_when=asyncio.FIRST_COMPLETED)
        for task in tasks:
            task.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)
        client_writer.close()
        server_writer.close()

    @contextmanager
    def running(self) -> Iterator[DelayProxy]:
        """Serve on `port` from a thread of its own until the block ends."""
        loop = asyncio.new_event_loop()
        started = threading.Event()

        async def serve() -> None:
            server = await asyncio.start_server(self._relay, "127.0.0.1", self.port)
            started.set()
            async with server:
                await server.serve_forever()

        loop.create_task(serve())
        thread = threading.Thread(target=loop.run_forever, daemon=True)
        thread.start()
        started.wait(5)
        try:
            yield self
        finally:
            asyncio.run_coroutine_threadsafe(_cancel_all(), loop).result(5)
            loop.call_soon_threadsafe(loop.stop)
            thread.join(5)
            loop.close()


async def _cancel_all() -> None:
    """End the server and every connection it relays, before the loop stops under them."""
    tasks = [task for task in asyncio.all_tasks() if task is not asyncio.current_task()]
    for task in tasks:
        task.cancel()
    await asyncio.gather(*tasks, return_exceptions=True)
