# `graspctl batch` over many scenes as an Indexed Job: pod i (JOB_COMPLETION_INDEX
# = i, set by Kubernetes) plans the manifest's scenes whose index % 4 == i and
# writes /results/<id>.json for each. Results are idempotent: a retried or
# re-run pod skips the scenes already done. Before applying (docs/batch.md):
#   kubectl -n graspd create configmap graspd-batch-manifest \
#       --from-file=real_clouds.yaml=deploy/batch/real_clouds.yaml
#   PVC graspd-data: the data folder (../shared/data); PVC graspd-batch-results: the results.
# The shard index is read by graspctl itself (--shard-index-env), so no shell
# is needed in the image and an unset index is an error, not shard 0.
apiVersion: batch/v1
kind: Job
metadata:
  name: graspd-batch
  namespace: graspd
  labels:
    app.kubernetes.io/name: graspd
    app.kubernetes.io/component: batch
spec:
  completionMode: Indexed
  completions: 4          # = --shards
  parallelism: 2
  backoffLimit: 8
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app.kubernetes.io/name: graspd
        app.kubernetes.io/component: batch
    spec:
      restartPolicy: OnFailure
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: batch
          image: graspd:latest
          imagePullPolicy: IfNotPresent
          args:
            - /opt/graspd/bin/graspctl
            - --server
            - dns:///graspd-headless.graspd.svc.cluster.local:50051
            # graspd takes TLS + a token (role planner) only; the Secret graspd-batch-client
            # holds ca.crt and token (docs/security.md "Kubernetes").
            - --tls-ca
            - /etc/graspd-client/ca.crt
            - --token-file
            - /etc/graspd-client/token
            - batch
            - --manifest
            - /etc/graspd-batch/real_clouds.yaml
            - --out
            - /results
            - --shard-index-env
            - JOB_COMPLETION_INDEX
            - --shards
            - "4"
            - --concurrency
            - "2"
          env:
            - name: GRASPD_DATA_DIR   # ${GRASPD_DATA_DIR} in the manifest
              value: /data
          resources:
            requests:
              cpu: 250m
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: manifest
              mountPath: /etc/graspd-batch
              readOnly: true
            - name: client
              mountPath: /etc/graspd-client
              readOnly: true
            - name: data
              mountPath: /data
              readOnly: true
            - name: results
              mountPath: /results
      volumes:
        - name: manifest
          configMap:
            name: graspd-batch-manifest
        - name: client
          secret:
            secretName: graspd-batch-client
            defaultMode: 0440
        - name: data
          persistentVolumeClaim:
            claimName: graspd-data
            readOnly: true
        - name: results
          persistentVolumeClaim:
            claimName: graspd-batch-results
