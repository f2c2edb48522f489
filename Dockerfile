# The service from the wheel, as docker-compose.yml runs it (web and worker share the image).
# The view's bundle is committed in app/static, so building needs no node.
FROM python:3.11-slim AS build
WORKDIR /src
COPY . .
RUN pip wheel --no-cache-dir --no-deps -w /wheels .

FROM python:3.11-slim
RUN useradd --create-home probepath
COPY --from=build /wheels /wheels
RUN pip install --no-cache-dir "$(ls /wheels/probepath-*.whl)[service]" && rm -rf /wheels
USER probepath
WORKDIR /home/probepath
ENV PROBEPATH_DATA_DIR=/home/probepath/data PROBEPATH_HOST=0.0.0.0
EXPOSE 8000
CMD ["probepath", "serve"]
